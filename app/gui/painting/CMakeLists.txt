# SPDX-License-Identifier: MIT
# How grid cells are drawn, for the value table (run/) and the reward editor (world/): Qt Gui only.
add_library(crawlerlab_gui_painting STATIC
    diverging_colour_map.cpp
    diverging_colour_map.h
    value_table_painting.cpp
    value_table_painting.h
    world_grid_painting.cpp
    world_grid_painting.h)
target_include_directories(crawlerlab_gui_painting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_gui_painting PUBLIC crawlerlab_sdk Qt6::Gui)

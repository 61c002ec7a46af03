# SPDX-License-Identifier: MIT
# The robot view (the simulated crawler's moves) and, for monitor mode, the robot link panel that talks to the
# robot over the host's robot link (robotlink/).
add_library(crawlerlab_gui_robot STATIC
    counter_chart.cpp
    counter_chart.h
    robot_panel.cpp
    robot_panel.h
    robot_panel_tables.cpp
    robot_view.cpp
    robot_view.h
    servo_view.cpp
    servo_view.h
    virtual_robot.cpp
    virtual_robot.h)
target_link_libraries(crawlerlab_gui_robot PUBLIC crawlerlab_gui_run crawlerlab_robotlink crawlerlab_painting Qt6::Widgets Qt6::Charts)
crawlerlab_precompile_from(crawlerlab_gui_robot crawlerlab_gui_world)
# "Start virtual robot" finds crawlerlab-vcrawler next to the program, or in the build tree it was built in.
if(CRAWLERLAB_BUILD_FIRMWARE)
  target_compile_definitions(crawlerlab_gui_robot PRIVATE CRAWLERLAB_BUILD_BIN_DIR="$<TARGET_FILE_DIR:crawlerlab-vcrawler>")
endif()

# SPDX-License-Identifier: MIT
# The edited world: the document and its undo commands, the reward and world editor, the world chooser, and
# the world's files (save, save as, the unsaved-edits question, autosave and recovery).
add_library(crawlerlab_gui_world STATIC
    world_autosave.cpp
    world_autosave.h
    preset_names.cpp
    preset_names.h
    save_places.cpp
    save_places.h
    world_chooser.cpp
    world_chooser.h
    world_document.cpp
    world_document.h
    world_edit_command.cpp
    world_edit_command.h
    world_editor_panel.cpp
    world_editor_panel.h
    world_files.cpp
    world_files.h
    world_grid_editor.cpp
    world_grid_editor.h)
target_include_directories(crawlerlab_gui_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_gui_world PUBLIC crawlerlab_gui_painting crawlerlab_sdk Qt6::Widgets)
# The rooms above this one compile with its precompiled widget headers (they all link Qt Widgets).
crawlerlab_precompile(crawlerlab_gui_world GUI)

# SPDX-License-Identifier: MIT
# The run's views: the setup panel (environment, algorithm, parameters, seed), the value table with its policy
# arrows, the run controls, and the learning curves.
add_library(crawlerlab_gui_run STATIC
    decimal_spin_box.cpp
    decimal_spin_box.h
    flow_layout.cpp
    flow_layout.h
    learning_curves_panel.cpp
    learning_curves_panel.h
    parameter_editor.cpp
    parameter_editor.h
    run_controls.cpp
    run_controls.h
    run_commands.cpp
    run_commands.h
    script_chooser.cpp
    script_chooser.h
    setup_panel.cpp
    setup_panel.h
    stuck_call_watch.cpp
    stuck_call_watch.h
    table_source_note.cpp
    table_source_note.h
    value_table_view.cpp
    value_table_view.h)
target_link_libraries(crawlerlab_gui_run PUBLIC crawlerlab_gui_painting crawlerlab_gui_world crawlerlab_session_file
                                                crawlerlab_charts Qt6::Widgets Qt6::Charts)
crawlerlab_precompile_from(crawlerlab_gui_run crawlerlab_gui_world)

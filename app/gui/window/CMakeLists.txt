# SPDX-License-Identifier: MIT
# The main window, which composes the rooms below it (and is the only one that knows them all), its error
# banner, and what starts it: the command-line options, the language menu, the user guide's screenshots.
add_library(crawlerlab_gui STATIC
    error_banner.cpp
    error_banner.h
    language_menu.cpp
    language_menu.h
    main_window.cpp
    main_window.h
    main_window_docks.cpp
    main_window_files.cpp
    main_window_menus.cpp
    main_window_reports.cpp
    screenshot_reports.cpp
    screenshot_writer.cpp
    screenshot_writer.h
    start_options.cpp
    start_options.h)
target_link_libraries(crawlerlab_gui PUBLIC crawlerlab_gui_world crawlerlab_gui_session crawlerlab_gui_run
                                            crawlerlab_gui_robot crawlerlab_gui_reports Qt6::Widgets)
crawlerlab_precompile_from(crawlerlab_gui crawlerlab_gui_world)

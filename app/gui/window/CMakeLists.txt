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
    main_window_help.cpp
    main_window_menus.cpp
    main_window_reports.cpp
    screenshot_reports.cpp
    screenshot_writer.cpp
    screenshot_writer.h
    shortcut_guard.cpp
    keys_back_to_the_run.cpp
    keys_back_to_the_run.h
    wheel_guard.cpp
    wheel_guard.h
    shortcut_guard.h
    start_options.cpp
    start_options.h
    window_settings.cpp
    window_settings.h)
target_link_libraries(crawlerlab_gui PUBLIC crawlerlab_gui_world crawlerlab_gui_session crawlerlab_gui_run
                                            crawlerlab_gui_robot crawlerlab_gui_reports Qt6::Widgets)
crawlerlab_precompile_from(crawlerlab_gui crawlerlab_gui_world)
# Help > User guide: the guide as installed beside the program, else the source tree's.
file(RELATIVE_PATH bindir_to_docdir /${CMAKE_INSTALL_BINDIR} /${CRAWLERLAB_INSTALL_DOCDIR}/docs)
target_compile_definitions(crawlerlab_gui PRIVATE CRAWLERLAB_BINDIR_TO_DOCDIR="${bindir_to_docdir}"
                                                  CRAWLERLAB_SOURCE_DOCDIR="${PROJECT_SOURCE_DIR}/docs")

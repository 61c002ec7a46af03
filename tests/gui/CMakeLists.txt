# SPDX-License-Identifier: MIT
# The GUI driven offscreen: the window, the value table, the run controls, the
# screenshots, and responsiveness by counts (frames keep coming while a
# full-speed run steps; the figures are in bench/); the window's
# controllers without a window, and the picture exporter (app/export).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)

add_executable(gui_tests
    gui_test_main.cpp
    gui_test_support.h
    main_window_test.cpp
    run_controls_test.cpp
    run_failure_test.cpp
    value_table_view_test.cpp
    responsiveness_test.cpp
    screenshot_test.cpp
    world_editor_test.cpp
    world_files_test.cpp
    autosave_test.cpp
    save_failure_test.cpp
    session_file_test.cpp
    robot_view_test.cpp
    learning_curves_test.cpp
    experiment_dialog_test.cpp
    export_test.cpp
    language_test.cpp
    controllers_test.cpp
    picture_export_test.cpp)
if(CRAWLERLAB_PYTHON)
  target_sources(gui_tests PRIVATE python_agent_gui_test.cpp)
  add_dependencies(gui_tests crawlerlab_python_agent)
endif()
target_link_libraries(gui_tests PRIVATE crawlerlab_gui GTest::gtest Qt6::Test Qt6::Svg)
crawlerlab_precompile(gui_tests WIDGETS GTEST)
target_compile_definitions(gui_tests PRIVATE CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CRAWLERLAB_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
# Monitor mode against the virtual crawler: compiled only where the virtual crawler is built.
if(CRAWLERLAB_BUILD_FIRMWARE)
  target_sources(gui_tests PRIVATE robot_panel_test.cpp)
  target_compile_definitions(gui_tests PRIVATE CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
  add_dependencies(gui_tests crawlerlab-vcrawler)
endif()
add_dependencies(gui_tests crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning crawlerlab_crawler
                 crawlerlab_crawler_table crawlerlab_nnapprox)
# One test at a time, as since the start: each drives a window's real event loop and frame timer, the robot
# panel's against a crawler in real time. (The responsiveness test, which once timed two runs, now counts.)
gtest_discover_tests(gui_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" RUN_SERIAL TRUE TIMEOUT 120)

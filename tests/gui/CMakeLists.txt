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
    picture_export_test.cpp
    layout_checks.h
    window_fit_test.cpp
    lesson_driver.h
    world_box_test.cpp
    number_entry_test.cpp
    run_keys_test.cpp
    status_bar_test.cpp
    counter_chart_test.cpp
    prompt_mnemonics_test.cpp
    parameter_labels_test.cpp
    editor_grid_fit_test.cpp
    help_menu_test.cpp
    german_messages_test.cpp
    huge_values_test.cpp
    editor_keys_test.cpp
    save_dialog_test.cpp)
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
  target_sources(gui_tests PRIVATE robot_panel_test.cpp virtual_robot_test.cpp)
  target_compile_definitions(gui_tests PRIVATE CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
  add_dependencies(gui_tests crawlerlab-vcrawler)
endif()
add_dependencies(gui_tests crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning crawlerlab_crawler
                 crawlerlab_crawler_table crawlerlab_nnapprox crawlerlab_serial_crawler)
# One test at a time, as since the start: each drives a window's real event loop and frame timer, the robot
# panel's against a crawler in real time. (The responsiveness test, which once timed two runs, now counts.)
gtest_discover_tests(gui_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" RUN_SERIAL TRUE TIMEOUT 120)

# The lesson (lesson_test.cpp): the real window on an X server of a projector's 1024x768 with a window manager
# (Xvfb and Openbox, started by on_x_display.sh for each run), in English and German; its own binary, since the
# other tests' window is the offscreen platform's 1280x800.
add_executable(gui_lesson_tests gui_test_main.cpp gui_test_support.h lesson_driver.h layout_checks.h lesson_test.cpp)
target_link_libraries(gui_lesson_tests PRIVATE crawlerlab_gui GTest::gtest Qt6::Test)
target_compile_definitions(gui_lesson_tests PRIVATE CRAWLERLAB_LESSON_TESTS CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(gui_lesson_tests crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning crawlerlab_crawler
                 crawlerlab_crawler_table crawlerlab_nnapprox)
foreach(language IN ITEMS en de)
  if(language STREQUAL "en")
    set(instance 0)
  else()
    set(instance 1)
  endif()
  add_test(NAME Lesson.TheTeachersPathWorksWithRealKeysAndClicks.${language}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/on_x_display.sh 1024x768 $<TARGET_FILE:gui_lesson_tests>
                   --gtest_filter=Languages/Lesson.*/${instance})
  # Its own X server, but the timing of its runs would suffer beside the responsiveness figures. Every stage's
  # screenshot stays in the build tree (lesson-shots/en-01-start.png, ...), to be looked at.
  set_tests_properties(Lesson.TheTeachersPathWorksWithRealKeysAndClicks.${language} PROPERTIES RUN_SERIAL TRUE TIMEOUT 180
                       ENVIRONMENT "CRAWLERLAB_LESSON_SHOTS=${PROJECT_BINARY_DIR}/lesson-shots")
endforeach()
# The user guide's pictures (docs/images) from the lesson's screenshots, English then German:
# `cmake --build build --target crawlerlab_doc_images`. Not part of the build: it rewrites files in the sources.
add_custom_target(crawlerlab_doc_images
    COMMAND ${CMAKE_COMMAND} -E env CRAWLERLAB_DOC_IMAGES=${PROJECT_SOURCE_DIR}/docs/images
            CRAWLERLAB_LESSON_SHOTS=${PROJECT_BINARY_DIR}/lesson-shots
            ${CMAKE_CURRENT_SOURCE_DIR}/on_x_display.sh 1024x768 $<TARGET_FILE:gui_lesson_tests> --gtest_filter=Languages/Lesson.*
    DEPENDS gui_lesson_tests
    COMMENT "Playing the lesson on Xvfb at 1024x768 for the user guide's pictures in docs/images"
    VERBATIM)

# The soak of monitor mode in the window (robot_panel_soak_test.cpp): 80 simulated seconds here; scripts/soak.sh
# runs an hour. Its own binary, so that the soak builds and runs without the other GUI tests.
if(CRAWLERLAB_BUILD_FIRMWARE)
  add_executable(gui_robot_soak_tests gui_test_main.cpp gui_test_support.h robot_panel_soak_test.cpp)
  target_link_libraries(gui_robot_soak_tests PRIVATE crawlerlab_gui GTest::gtest Qt6::Test)
  target_compile_definitions(gui_robot_soak_tests PRIVATE CRAWLERLAB_SOAK_TESTS
                             CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins"
                             CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
  add_dependencies(gui_robot_soak_tests crawlerlab-vcrawler crawlerlab_gridworld crawlerlab_valueiteration
                   crawlerlab_crawler_table)
  gtest_discover_tests(gui_robot_soak_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" RUN_SERIAL TRUE TIMEOUT 120)
endif()

# The lesson's robot stages (lesson_robot_stages.cpp, also for the lesson test): the virtual robot from the panel,
# its tables, remote mode; where the virtual robot is built.
if(CRAWLERLAB_BUILD_FIRMWARE)
  add_executable(gui_lesson_robot_tests gui_test_main.cpp gui_test_support.h lesson_driver.h lesson_robot_stages.h
                                        lesson_robot_stages.cpp lesson_robot_test.cpp)
  target_link_libraries(gui_lesson_robot_tests PRIVATE crawlerlab_gui GTest::gtest Qt6::Test)
  target_compile_definitions(gui_lesson_robot_tests PRIVATE CRAWLERLAB_LESSON_TESTS
                                                            CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
  add_dependencies(gui_lesson_robot_tests crawlerlab-vcrawler crawlerlab_crawler_table crawlerlab_qlearning
                   crawlerlab_valueiteration crawlerlab_nnapprox crawlerlab_serial_crawler)
  foreach(language IN ITEMS en de)
    if(language STREQUAL "en")
      set(instance 0)
    else()
      set(instance 1)
    endif()
    add_test(NAME Lesson.TheRobotStagesWorkWithRealKeysAndClicks.${language}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/on_x_display.sh 1024x768 $<TARGET_FILE:gui_lesson_robot_tests>
                     --gtest_filter=Languages/LessonRobot.*/${instance})
    set_tests_properties(Lesson.TheRobotStagesWorkWithRealKeysAndClicks.${language} PROPERTIES
                         RUN_SERIAL TRUE TIMEOUT 180)
  endforeach()
endif()

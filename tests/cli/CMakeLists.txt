# SPDX-License-Identifier: MIT
crawlerlab_add_test(cli_tests
  SOURCES
    cli_solve_test.cpp
    cli_learn_test.cpp
    cli_plugins_test.cpp
    cli_faults_test.cpp
    cli_watched_plugins_test.cpp
    cli_robustness_test.cpp
    cli_robot_input_test.cpp
    cli_language_test.cpp
    cli_runner.h
  LIBS Qt6::Core)
add_dependencies(cli_tests crawlerlab-cli)
target_compile_definitions(cli_tests PRIVATE CRAWLERLAB_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins/test-plugins"
                                             CRAWLERLAB_ODD_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins/odd-plugins")
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
if(CRAWLERLAB_SANITIZE)
  target_compile_definitions(cli_tests PRIVATE CRAWLERLAB_SANITIZED_BUILD)
endif()
add_dependencies(cli_tests crawlerlab_test_good crawlerlab_test_wrong_iid crawlerlab_test_api_mismatch
                 crawlerlab_test_null_factory crawlerlab_test_not_a_plugin crawlerlab_test_faulty
                 crawlerlab_test_faulty_environment crawlerlab_test_control_id)

# The classroom exercises (docs/exercises.md): each runs a shipped experiment file with the real CLI (whose
# experiment command needs the charts of a build with the GUI).
if(TARGET crawlerlab_charts)
  crawlerlab_add_test(cli_exercise_tests
    SOURCES
      cli_exercises_test.cpp
      cli_runner.h
    LIBS Qt6::Core)
  add_dependencies(cli_exercise_tests crawlerlab-cli crawlerlab_gridworld crawlerlab_crawler crawlerlab_crawler_table
                   crawlerlab_valueiteration)
endif()

# The conventions of every program: --version, exit codes, `-`, JSON numbers, crawlerlab-vcrawler's options and
# the manual pages (which the sanitizer build does not make: packaging/CMakeLists.txt).
if(TARGET crawlerlab AND TARGET crawlerlab-vcrawler)
  crawlerlab_add_test(cli_convention_tests
    SOURCES
      cli_conventions_test.cpp
      cli_strict_input_test.cpp
      workbench_command_line_test.cpp
      cli_edge_cases_test.cpp
      cli_runner.h
    LIBS Qt6::Core)
  add_dependencies(cli_convention_tests crawlerlab-cli crawlerlab crawlerlab-vcrawler crawlerlab_gridworld
                   crawlerlab_valueiteration crawlerlab_crawler crawlerlab_crawler_table)
  target_compile_definitions(cli_convention_tests PRIVATE CRAWLERLAB_VERSION="${PROJECT_VERSION}")
  # The grader's `-` outputs are shown with a Python agent, which needs the Python plugin.
  if(CRAWLERLAB_PYTHON)
    add_dependencies(cli_convention_tests crawlerlab_python_agent)
    target_compile_definitions(cli_convention_tests PRIVATE CRAWLERLAB_PYTHON_AGENTS=1)
  endif()
  if(NOT CRAWLERLAB_SANITIZE)
    add_dependencies(cli_convention_tests crawlerlab_man_pages)
    target_compile_definitions(cli_convention_tests PRIVATE CRAWLERLAB_MAN_PAGES=1)
  endif()
endif()

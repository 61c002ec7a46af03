# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# The grader: the assignment format and the checks in process; the CLI's grade command with deliberately broken
# agents (crashes, hangs, exceptions, memory, output floods, forks), the shipped assignments with reference and
# broken solutions, and the reports (JSON, JUnit XML, the summary CSV).
crawlerlab_add_test(grading_tests
  SOURCES
    grading_assignment_test.cpp
    grading_checks_test.cpp
    grading_reference_test.cpp
    grading_submission_folder_test.cpp
  LIBS crawlerlab_grading)
target_include_directories(grading_tests PRIVATE ${PROJECT_SOURCE_DIR})

# Misbehaving C++ plugins, one per fault, in a folder of their own (graded as a folder of submissions).
set(misbehaving_dir ${CMAKE_CURRENT_BINARY_DIR}/misbehaving-plugins)
set(misbehaving_plugins)
set(fault_number 1)
foreach(fault crashes hangs hogs_memory hogs_memory_when_loaded)
  crawlerlab_add_plugin(crawlerlab_test_grading_${fault}
    SOURCES agents/misbehaving_plugin.cpp agents/misbehaving.json OUTPUT_DIRECTORY ${misbehaving_dir})
  target_compile_definitions(crawlerlab_test_grading_${fault} PRIVATE MISBEHAVIOUR=${fault_number})
  list(APPEND misbehaving_plugins crawlerlab_test_grading_${fault})
  math(EXPR fault_number "${fault_number} + 1")
endforeach()

crawlerlab_add_test(grading_cli_tests
  SOURCES
    grading_isolation_test.cpp
    grading_assignments_test.cpp
    grading_cli_checks_test.cpp
    grading_reach_test.cpp
    ../cli/cli_runner.h
  LIBS Qt6::Core)
target_include_directories(grading_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(grading_cli_tests PRIVATE CRAWLERLAB_MISBEHAVING_PLUGIN_DIR="${misbehaving_dir}")
# Under AddressSanitizer a null dereference is the sanitizer's report and abort, an allocation that fails its
# own report, and the worker runs without RLIMIT_AS (app/grading): the broken C++ plugins' tests expect the plain
# build's signals and limits, so the sanitizer build leaves them out.
if(CRAWLERLAB_SANITIZE)
  target_compile_definitions(grading_cli_tests PRIVATE CRAWLERLAB_SANITIZED_BUILD)
endif()
add_dependencies(grading_cli_tests crawlerlab-cli ${misbehaving_plugins})
if(CRAWLERLAB_PYTHON)
  target_compile_definitions(grading_cli_tests PRIVATE CRAWLERLAB_WITH_PYTHON_AGENT)
  add_dependencies(grading_cli_tests crawlerlab_python_agent)
endif()

# The planning assignments' solutions: the reference (BUG 0) and its classic mistakes, value iteration and
# policy evaluation from one source.
set(solution_dir ${CMAKE_CURRENT_BINARY_DIR}/solutions)
set(solution_plugins)
foreach(variant "value_iteration 1 0" "value_iteration_off_by_one 1 1" "value_iteration_gamma_ignored 1 2"
                "value_iteration_first_tie_only 1 3" "policy_evaluation 0 0" "policy_evaluation_off_by_one 0 1"
                "policy_evaluation_gamma_ignored 0 2")
  separate_arguments(variant)
  list(GET variant 0 name)
  list(GET variant 1 optimal)
  list(GET variant 2 bug)
  crawlerlab_add_plugin(crawlerlab_solution_${name}
    SOURCES solutions/planner_solution.cpp solutions/planner_solution.json OUTPUT_DIRECTORY ${solution_dir})
  target_compile_definitions(crawlerlab_solution_${name} PRIVATE VALUE_ITERATION=${optimal} BUG=${bug})
  list(APPEND solution_plugins crawlerlab_solution_${name})
endforeach()
add_dependencies(grading_cli_tests ${solution_plugins})
target_compile_definitions(grading_cli_tests PRIVATE CRAWLERLAB_SOLUTION_DIR="${solution_dir}")

# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Grading: assignment files, a student's agent run in a worker process under limits, the checks against the
# planner and the reports (docs/grading.md). A static library over the sdk that the CLI and the tests link.
add_library(crawlerlab_grading STATIC
    assignment.cpp
    assignment.h
    grade_report.cpp
    grade_report.h
    grader.cpp
    grader.h
    grading_checks.cpp
    grading_checks.h
    grading_run.cpp
    grading_run.h
    isolated_run.cpp
    isolated_run.h
    no_child_processes.cpp
    no_child_processes.h
    output_overlap.cpp
    output_overlap.h
    output_target.cpp
    output_target.h
    reference_values.cpp
    reference_values.h
    submission_folder.cpp
    submission_folder.h
    worker_namespace.cpp
    worker_namespace.h)
target_link_libraries(crawlerlab_grading PUBLIC crawlerlab_sdk crawlerlab_gridworld_environment)
crawlerlab_precompile(crawlerlab_grading CORE)
if(CRAWLERLAB_SANITIZE)
  target_compile_definitions(crawlerlab_grading PRIVATE CRAWLERLAB_SANITIZED_BUILD)
endif()

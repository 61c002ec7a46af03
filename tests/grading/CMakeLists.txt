# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# The grader: the assignment format and the checks in process; the CLI's grade command with deliberately broken
# agents (crashes, hangs, exceptions, memory, output floods, forks), the shipped assignments with reference and
# broken solutions, and the reports (JSON, JUnit XML, the summary CSV).
crawlerlab_add_test(grading_tests
  SOURCES
    grading_assignment_test.cpp
    grading_checks_test.cpp
  LIBS crawlerlab_grading)
target_include_directories(grading_tests PRIVATE ${PROJECT_SOURCE_DIR})

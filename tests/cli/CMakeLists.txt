# SPDX-License-Identifier: MIT
crawlerlab_add_test(cli_tests
  SOURCES
    cli_solve_test.cpp
    cli_learn_test.cpp
    cli_runner.h
  LIBS Qt6::Core)
add_dependencies(cli_tests crawlerlab-cli)

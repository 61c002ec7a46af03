# SPDX-License-Identifier: MIT
crawlerlab_add_test(core_tests
  SOURCES
    rng_test.cpp
  LIBS crawlerlab_core)

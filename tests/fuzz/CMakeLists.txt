# SPDX-License-Identifier: MIT
# The fuzz targets' checks (fuzz/) over their seed corpora and over the input of every crash the fuzzers
# found (tests/data/fuzz-regressions/<target>), against the libraries the programs use. In the sanitizer build
# (scripts/sanitize.sh) they run under UndefinedBehaviorSanitizer with float-cast-overflow, the undefined
# conversions those inputs once hit (cmake/Sanitizers.cmake).
crawlerlab_add_test(fuzz_regression_tests
  SOURCES
    fuzz_regression_test.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/world_file_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/session_file_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/protocol_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/protocol_fuzz_checks.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/dynamixel_fuzzer.cpp
  LIBS crawlerlab_sdk crawlerlab_session_file crawlerlab_core Qt6::Core)
target_compile_definitions(fuzz_regression_tests PRIVATE CRAWLERLAB_FUZZ_NO_ENTRY)

# SPDX-License-Identifier: MIT
# The fuzz targets' checks (fuzz/) over their seed corpora and over the input of every crash the fuzzers
# found (tests/data/fuzz-regressions/<target>), in the normal build. The world-file, session-file and
# protocol sources are compiled into this test once more, with gcc's UndefinedBehaviorSanitizer, so that
# the undefined conversions those inputs once hit fail here as well, not only in the clang fuzz build.
# gcc leaves float-cast-overflow out of -fsanitize=undefined; those conversions are what the fuzzers found.
include(${PROJECT_SOURCE_DIR}/fuzz/file_sources.cmake)
set(fuzz_ub -fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=all)
crawlerlab_add_test(fuzz_regression_tests
  SOURCES
    fuzz_regression_test.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/world_file_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/session_file_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/protocol_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/fuzz/protocol_fuzz_checks.cpp
    ${CRAWLERLAB_FUZZ_FILE_SOURCES}
    ${PROJECT_SOURCE_DIR}/core/protocol/wire.cpp
    ${PROJECT_SOURCE_DIR}/core/protocol/frame_decoder.cpp
    ${PROJECT_SOURCE_DIR}/core/protocol/messages.cpp
    ${PROJECT_SOURCE_DIR}/core/protocol/message_builders.cpp
    ${PROJECT_SOURCE_DIR}/core/protocol/table_transfer.cpp
    ${PROJECT_SOURCE_DIR}/core/protocol/duplicate_filter.cpp
  LIBS crawlerlab_core Qt6::Core)
# Not linked with crawlerlab_sdk: these copies of the world-file code are the ones the test exercises.
target_compile_definitions(fuzz_regression_tests PRIVATE CRAWLERLAB_FUZZ_NO_ENTRY CRAWLERLAB_SDK_LIBRARY)
target_include_directories(fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_regression_tests PRIVATE ${fuzz_ub})
target_link_options(fuzz_regression_tests PRIVATE ${fuzz_ub})

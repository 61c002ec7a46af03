# SPDX-License-Identifier: MIT
# libFuzzer targets (configure with -DCRAWLERLAB_FUZZ=ON and clang++-14; scripts/fuzz.sh does both):
#   world_file_fuzzer    parseWorld() on arbitrary bytes, as loadWorld() parses a file's contents
#   session_file_fuzzer  parseSession() on arbitrary bytes, as the GUI's File > Open session does
#   protocol_fuzzer      arbitrary bytes through both ends of the robot link's codec (core/protocol)
#   dynamixel_fuzzer     arbitrary bytes on the AX-12 bus through the Protocol 1.0 parser (core/dynamixel)
# Everything here, core/ included, is compiled with coverage instrumentation, AddressSanitizer and
# UndefinedBehaviorSanitizer; any sanitizer report aborts, so libFuzzer counts it as a crash. Qt itself is
# Debian's gcc-built library and is not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CRAWLERLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "-DCMAKE_C_COMPILER=clang-14 (Debian packages clang-14 and libclang-rt-14-dev)")
endif()

set(sanitizers "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link ${sanitizers} -g")
string(APPEND CMAKE_C_FLAGS " -fsanitize=fuzzer-no-link ${sanitizers} -g")
string(APPEND CMAKE_EXE_LINKER_FLAGS " ${sanitizers}")

# core/ as in the normal build (freestanding flags included), without the AVR check.
set(CRAWLERLAB_AVR_CHECK OFF)
add_subdirectory(${PROJECT_SOURCE_DIR}/core ${PROJECT_BINARY_DIR}/core)

# The sdk (world files) and the GUI's session-file library, the same targets as in the normal build, instrumented
# like everything here; neither needs Qt Gui or Widgets.
set(CMAKE_AUTOMOC ON)
include(${PROJECT_SOURCE_DIR}/cmake/PrecompiledHeaders.cmake)
add_subdirectory(${PROJECT_SOURCE_DIR}/sdk ${PROJECT_BINARY_DIR}/sdk)
add_subdirectory(${PROJECT_SOURCE_DIR}/app/gui/session ${PROJECT_BINARY_DIR}/app/gui/session)

function(crawlerlab_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

crawlerlab_add_fuzzer(world_file_fuzzer crawlerlab_sdk)
crawlerlab_add_fuzzer(session_file_fuzzer crawlerlab_session_file)
crawlerlab_add_fuzzer(protocol_fuzzer crawlerlab_core)
target_sources(protocol_fuzzer PRIVATE protocol_fuzz_checks.cpp protocol_fuzz_checks.h)
crawlerlab_add_fuzzer(dynamixel_fuzzer crawlerlab_core)

# Writes the protocol seed corpus (fuzz/corpus/protocol): a valid frame of every message type and direction
# and a few damaged ones. Run again after a protocol change: build-fuzz/bin/protocol_seeds fuzz/corpus/protocol
add_executable(protocol_seeds protocol_seeds.cpp)
target_link_libraries(protocol_seeds PRIVATE crawlerlab_core)

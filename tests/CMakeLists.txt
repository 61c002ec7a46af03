# SPDX-License-Identifier: MIT
find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# crawlerlab_add_test(name SOURCES ... [LIBS ...]): one GoogleTest binary,
# its tests discovered into ctest. CRAWLERLAB_SOURCE_DIR lets tests find
# worlds/ and test data; CRAWLERLAB_BINARY_DIR the built programs.
function(crawlerlab_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "crawlerlab_add_test: unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE CRAWLERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CRAWLERLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

add_subdirectory(core)
add_subdirectory(sdk)
add_subdirectory(plugins)
add_subdirectory(nnapprox)
add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(crawler)
add_subdirectory(experiment)
add_subdirectory(gui)
add_subdirectory(firmware)
add_subdirectory(robot)
add_subdirectory(translations)
add_subdirectory(fuzz)
add_subdirectory(architecture)
if(CRAWLERLAB_PYTHON)
  add_subdirectory(python)
endif()

if(CRAWLERLAB_AVR_CHECK)
  # The ATmega32 build is part of ALL; this prints its size in the test log
  # and fails if it was not produced.
  add_test(NAME core.AvrBuildFitsTheAtmega32
           COMMAND ${AVR_SIZE} -C --mcu=atmega32 ${PROJECT_BINARY_DIR}/avr-check/core_avr_check.elf)
endif()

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
add_subdirectory(grading)
# The experiments' tests check their charts; a build without the GUI has neither charts nor the workbench.
if(TARGET crawlerlab_charts)
  add_subdirectory(experiment)
endif()
if(TARGET crawlerlab)
  add_subdirectory(gui)
endif()
add_subdirectory(firmware)
add_subdirectory(robot)
add_subdirectory(translations)
# The fuzz targets' regression runs include the session files, which belong to the workbench.
if(TARGET crawlerlab_session_file)
  add_subdirectory(fuzz)
endif()
add_subdirectory(architecture)
if(CRAWLERLAB_PYTHON)
  add_subdirectory(python)
endif()

if(CRAWLERLAB_AVR_CHECK)
  # The ATmega32 build is part of ALL; this fails if it was not produced or does not fit the ATmega32's 32 KB of
  # flash and 2 KB of RAM (cmake/check_avr_image.cmake).
  add_test(NAME core.AvrBuildFitsTheAtmega32
           COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=${PROJECT_BINARY_DIR}/avr-check/core_avr_check.elf
                   -DFLASH=32768 -DRAM=2048 -P ${PROJECT_SOURCE_DIR}/cmake/check_avr_image.cmake)
  # The check itself: the same image against an MCU too small for it, by flash and by RAM, is refused by name.
  add_test(NAME core.AvrFitCheckRefusesTooLittleFlash
           COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=${PROJECT_BINARY_DIR}/avr-check/core_avr_check.elf
                   -DFLASH=1024 -DRAM=2048 -P ${PROJECT_SOURCE_DIR}/cmake/check_avr_image.cmake)
  add_test(NAME core.AvrFitCheckRefusesTooLittleRam
           COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=${PROJECT_BINARY_DIR}/avr-check/core_avr_check.elf
                   -DFLASH=32768 -DRAM=16 -P ${PROJECT_SOURCE_DIR}/cmake/check_avr_image.cmake)
  set_tests_properties(core.AvrFitCheckRefusesTooLittleFlash PROPERTIES
                       PASS_REGULAR_EXPRESSION "does not fit:.*flash: [0-9]+ B .* exceeds the MCU's 1024 B")
  set_tests_properties(core.AvrFitCheckRefusesTooLittleRam PROPERTIES
                       PASS_REGULAR_EXPRESSION "does not fit:.*RAM: [0-9]+ B .* exceeds the MCU's 16 B")
endif()

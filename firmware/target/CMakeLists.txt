# SPDX-License-Identifier: MIT
# The ATmega32 build of the firmware: a project of its own, configured with cmake/avr-toolchain.cmake.
# The top-level build runs it as an ExternalProject (firmware/CMakeLists.txt); standalone:
#   cmake -S firmware/target -B build-avr -DCMAKE_TOOLCHAIN_FILE=cmake/avr-toolchain.cmake -G Ninja
cmake_minimum_required(VERSION 3.25)
project(CrawlerLabFirmware LANGUAGES C CXX)

set(CRAWLERLAB_FIRMWARE_ROWS 5 CACHE STRING "Grid rows (2..10)")
set(CRAWLERLAB_FIRMWARE_COLS 5 CACHE STRING "Grid columns (2..10)")
set(CRAWLERLAB_FIRMWARE_NAME crawlerlab-firmware CACHE STRING "Name of the .elf and .hex")
# prototype: the ATmega32 board with hobby servos; lab: the laboratory crawler's ATmega644P with the AX-12 bus
# (configure the lab board with -DAVR_MCU=atmega644p as well).
set(CRAWLERLAB_FIRMWARE_BOARD prototype CACHE STRING "prototype or lab")
get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# The same warning flags as the host build (cmake/Warnings.cmake), and core/ as the library the host links too,
# compiled for the AVR: the linker takes only the objects the robot uses (the fixed-point learners, the random
# numbers, the codec) and --gc-sections drops what they do not call.
include(${root}/cmake/Warnings.cmake)
link_libraries(crawlerlab_warnings)
add_subdirectory(${root}/core ${CMAKE_CURRENT_BINARY_DIR}/core)
# avr-g++ takes gnu++14 (its newest complete standard) for inline assembly.
set_target_properties(crawlerlab_core PROPERTIES CXX_EXTENSIONS ON)
# avr-gcc turns switches into lookup tables (CSWTCH) that it copies into SRAM at start-up: 48 bytes of the codec's
# payload kinds and sizes that the 10x10 prototype's stack needs more. Plain compare chains cost a little flash.
target_compile_options(crawlerlab_core PRIVATE -fno-tree-switch-conversion)
# The sweep runs after every move: -O2 for the learners (inlined 16x16 products, fewer spills) costs a little flash.
set_source_files_properties(${root}/core/compact_learning.cpp TARGET_DIRECTORY crawlerlab_core
                            PROPERTIES COMPILE_OPTIONS -O2)
set(app_sources learner.cpp table_writer.cpp robot.cpp robot_link.cpp main.cpp)
if(CRAWLERLAB_FIRMWARE_BOARD STREQUAL "lab")
  if(NOT AVR_MCU STREQUAL "atmega644p")
    message(FATAL_ERROR "the lab board is an ATmega644P: configure with -DAVR_MCU=atmega644p")
  endif()
  list(APPEND app_sources servo_joints.cpp bus_exchange.cpp)
  set(hal_sources ${root}/firmware/hal/avr_lab/hal_avr_lab.cpp ${root}/firmware/hal/avr_lab/servo_bus_avr_lab.cpp
                  ${root}/firmware/hal/avr/hal_avr_shared.cpp)
  set(lab_board 1)
elseif(CRAWLERLAB_FIRMWARE_BOARD STREQUAL "prototype")
  list(APPEND app_sources pwm_joints.cpp)
  set(hal_sources ${root}/firmware/hal/avr/hal_avr.cpp ${root}/firmware/hal/avr/hal_avr_shared.cpp)
  set(lab_board 0)
else()
  message(FATAL_ERROR "CRAWLERLAB_FIRMWARE_BOARD is prototype or lab, not ${CRAWLERLAB_FIRMWARE_BOARD}")
endif()
list(TRANSFORM app_sources PREPEND ${root}/firmware/app/)

add_executable(${CRAWLERLAB_FIRMWARE_NAME} ${app_sources} ${hal_sources} ${root}/firmware/hal/avr/mcu_section.c)
set_target_properties(${CRAWLERLAB_FIRMWARE_NAME} PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON C_STANDARD 11)
target_include_directories(${CRAWLERLAB_FIRMWARE_NAME} PRIVATE ${root})
# avr_mcu_section.h (simavr's .mmcu tag) only for the C file that uses it.
set_source_files_properties(${root}/firmware/hal/avr/mcu_section.c PROPERTIES INCLUDE_DIRECTORIES /usr/include/simavr/avr)
target_compile_definitions(${CRAWLERLAB_FIRMWARE_NAME} PRIVATE CRAWLER_GRID_ROWS=${CRAWLERLAB_FIRMWARE_ROWS}
                                                               CRAWLER_GRID_COLS=${CRAWLERLAB_FIRMWARE_COLS}
                                                               CRAWLER_LAB_BOARD=${lab_board})
target_link_libraries(${CRAWLERLAB_FIRMWARE_NAME} PRIVATE crawlerlab_core)

set(elf ${CMAKE_CURRENT_BINARY_DIR}/${CRAWLERLAB_FIRMWARE_NAME}.elf)
add_custom_command(TARGET ${CRAWLERLAB_FIRMWARE_NAME} POST_BUILD
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom -R .mmcu ${elf} ${CRAWLERLAB_FIRMWARE_NAME}.hex
    COMMAND ${AVR_SIZE} -C --mcu=${AVR_MCU} ${elf}
    COMMENT "${CRAWLERLAB_FIRMWARE_NAME} (${CRAWLERLAB_FIRMWARE_ROWS}x${CRAWLERLAB_FIRMWARE_COLS}): hex and size"
    VERBATIM)
install(FILES ${elf} ${CMAKE_CURRENT_BINARY_DIR}/${CRAWLERLAB_FIRMWARE_NAME}.hex DESTINATION .)

# The HAL's test images (tests/firmware/avr), linked from this board's HAL sources, where the top-level build asks
# for them (one configuration per board): the UART echo for the ring flood, the Q1.15 multiply check.
if(CRAWLERLAB_FIRMWARE_HAL_CHECKS)
  foreach(check uart_echo q15_multiply)
    string(REPLACE "_" "-" suffix ${check})
    set(image ${CRAWLERLAB_FIRMWARE_NAME}-${suffix})
    add_executable(${image} ${root}/tests/firmware/avr/${check}.cpp ${hal_sources} ${root}/firmware/hal/avr/mcu_section.c)
    set_target_properties(${image} PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON C_STANDARD 11)
    target_include_directories(${image} PRIVATE ${root})
    target_compile_definitions(${image} PRIVATE CRAWLER_LAB_BOARD=${lab_board})
    target_link_libraries(${image} PRIVATE crawlerlab_core)
  endforeach()
endif()

# SPDX-License-Identifier: MIT
if(NOT CRAWLERLAB_BUILD_FIRMWARE)
  return()
endif()

# Every image against its MCU's flash and RAM (cmake/check_avr_image.cmake; tests/CMakeLists.txt shows the check
# refusing an image too large). The stack's reserve in RAM is measured in simavr (lab_sim_test).
find_program(AVR_SIZE avr-size REQUIRED)
# The ATmega32's 32 KB and 2 KB, the ATmega644P's 64 KB and 4 KB.
foreach(image IN ITEMS "FIRMWARE;32768;2048" "FIRMWARE_10X10;32768;2048" "FIRMWARE_LAB;65536;4096"
                       "FIRMWARE_LAB_10X10;65536;4096")
  list(GET image 0 var)
  list(GET image 1 flash)
  list(GET image 2 ram)
  set(elf ${CRAWLERLAB_${var}_ELF})
  get_filename_component(name ${elf} NAME_WE)
  add_test(NAME firmware.ImageFitsItsMcu.${name}
           COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=${elf} -DFLASH=${flash} -DRAM=${ram}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_avr_image.cmake)
endforeach()

# The firmware's logic on the fake HAL, and core's fixed-point learners against the float ones.
crawlerlab_add_test(firmware_logic_test
  SOURCES compact_exploration_test.cpp compact_learning_test.cpp firmware_logic_test.cpp
  LIBS crawlerlab_firmware_host)

# The firmware's side of the frame check negotiated in the Hello.
crawlerlab_add_test(firmware_frame_check_test
  SOURCES firmware_frame_check_test.cpp
  LIBS crawlerlab_firmware_host)

# The host's RobotLink against firmware from before the CRC-32 frame check: it falls back to the CRC-16.
crawlerlab_add_test(old_firmware_link_test
  SOURCES old_firmware_link_test.cpp
  LIBS crawlerlab_firmware_crc16_host crawlerlab_robotlink)

# The lab board's logic on the fake HAL with two simulated AX-12s on its bus.
crawlerlab_add_test(lab_firmware_test
  SOURCES lab_firmware_test.cpp ax12_servo_test.cpp
  LIBS crawlerlab_firmware_lab_host crawlerlab_ax12_sim)

# The STK500v1 programmer of the virtual crawler, byte for byte.
crawlerlab_add_test(stk500_programmer_test
  SOURCES stk500_programmer_test.cpp
  LIBS crawlerlab_vcrawler)

# The real ELF in simavr: the protocol vectors, learning to crawl, the invert switch, garbage, the sweep's cycles.
crawlerlab_add_test(firmware_sim_test
  SOURCES firmware_gait_test.cpp firmware_sim_test.cpp
  LIBS crawlerlab_vcrawler)
target_compile_definitions(firmware_sim_test PRIVATE
  CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}" CRAWLERLAB_FIRMWARE_10X10_ELF="${CRAWLERLAB_FIRMWARE_10X10_ELF}"
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
add_dependencies(firmware_sim_test crawlerlab-vcrawler)

# The lab image in simavr on the virtual lab crawler (two simulated AX-12s on USART1).
crawlerlab_add_test(lab_sim_test
  SOURCES lab_sim_test.cpp
  LIBS crawlerlab_vcrawler)
target_compile_definitions(lab_sim_test PRIVATE
  CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}" CRAWLERLAB_FIRMWARE_10X10_ELF="${CRAWLERLAB_FIRMWARE_10X10_ELF}"
  CRAWLERLAB_FIRMWARE_LAB_ELF="${CRAWLERLAB_FIRMWARE_LAB_ELF}"
  CRAWLERLAB_FIRMWARE_LAB_10X10_ELF="${CRAWLERLAB_FIRMWARE_LAB_10X10_ELF}")

# The HALs' own test images (tests/firmware/avr) in simavr: both boards' UART rings flooded both ways for a
# simulated minute, and core's assembly Q1.15 multiply against the portable one and an exact reference; and the
# ring itself (firmware/hal/byte_ring.h) on the host.
crawlerlab_add_test(hal_sim_test
  SOURCES hal_sim_test.cpp byte_ring_test.cpp
  LIBS crawlerlab_vcrawler)
target_compile_definitions(hal_sim_test PRIVATE
  CRAWLERLAB_HAL_CHECKS_PROTOTYPE="${CRAWLERLAB_HAL_CHECKS_PROTOTYPE}"
  CRAWLERLAB_HAL_CHECKS_LAB="${CRAWLERLAB_HAL_CHECKS_LAB}")

# Every robot image's rings store (and load) the element before the index the other side reads, in its code.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(AVR_NM avr-nm REQUIRED)
find_program(AVR_OBJDUMP avr-objdump REQUIRED)
add_test(NAME firmware.RingsPublishTheElementBeforeTheIndex
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_ring_order.py ${AVR_NM} ${AVR_OBJDUMP}
                 ${CRAWLERLAB_FIRMWARE_ELF} ${CRAWLERLAB_FIRMWARE_10X10_ELF} ${CRAWLERLAB_FIRMWARE_LAB_ELF}
                 ${CRAWLERLAB_FIRMWARE_LAB_10X10_ELF})
# Exercise 6's experiment script (docs/exercises.md) on one short run per algorithm: it runs the virtual crawler,
# reads its gait report and writes the CSV and the chart. The exercise's outcome is firmware_gait_test's.
add_test(NAME firmware.OnboardAlgorithmsExperimentRuns
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/experiments/onboard_algorithms.py
                 --vcrawler $<TARGET_FILE:crawlerlab-vcrawler> --out ${CMAKE_CURRENT_BINARY_DIR}/onboard
                 --seeds 1 --seconds 15)
set_tests_properties(firmware.OnboardAlgorithmsExperimentRuns PROPERTIES
                     PASS_REGULAR_EXPRESSION "value-iteration: >= 90 % of the best gait: median [0-9.]+ steps, 1 of 1 runs")
# A misspelt algorithm is refused by name, not run as the default.
add_test(NAME firmware.VirtualCrawlerRefusesAnUnknownAlgorithm
         COMMAND crawlerlab-vcrawler --algorithm sarsa --seconds 1)
set_tests_properties(firmware.VirtualCrawlerRefusesAnUnknownAlgorithm PROPERTIES
                     PASS_REGULAR_EXPRESSION "--algorithm sarsa: wants value-iteration or qlearning")

# A mistyped --pty path that names a file of the user's (or /etc/passwd, as root) is refused and the file stays.
add_test(NAME firmware.VirtualCrawlerNeverReplacesAFileAtItsPtyPath
         COMMAND sh -c "d=$(mktemp -d) && echo keep > $d/f && ! $<TARGET_FILE:crawlerlab-vcrawler> --pty $d/f --seconds 0.1 --speed max 2> $d/err && grep -q 'it stays as it is' $d/err && grep -qx keep $d/f && test ! -L $d/f && rm -r $d")

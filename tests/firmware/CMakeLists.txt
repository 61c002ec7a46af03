# SPDX-License-Identifier: MIT
if(NOT CRAWLERLAB_BUILD_FIRMWARE)
  return()
endif()

# The firmware's logic on the fake HAL, and core's fixed-point learners against the float ones.
crawlerlab_add_test(firmware_logic_test
  SOURCES compact_learning_test.cpp firmware_logic_test.cpp
  LIBS crawlerlab_firmware_host)

# The lab board's logic on the fake HAL with two simulated AX-12s on its bus.
crawlerlab_add_test(lab_firmware_test
  SOURCES lab_firmware_test.cpp ax12_servo_test.cpp
  LIBS crawlerlab_firmware_lab_host crawlerlab_ax12_sim)

# The real ELF in simavr: the protocol vectors, learning to crawl, the invert switch, garbage, the sweep's cycles.
crawlerlab_add_test(firmware_sim_test
  SOURCES firmware_sim_test.cpp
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

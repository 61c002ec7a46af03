# SPDX-License-Identifier: MIT
if(NOT CRAWLERLAB_BUILD_FIRMWARE)
  return()
endif()

# The host's robot link against the real firmware ELF: in-process on the simulated clock (deterministic), and
# end to end through crawlerlab-cli robot and crawlerlab-vcrawler on a pseudo-terminal.
crawlerlab_add_test(robot_link_test
  SOURCES robot_link_test.cpp robot_cli_test.cpp robot_lab_link_test.cpp robot_gait_time_test.cpp
    robot_cli_replies_test.cpp robot_frame_check_test.cpp
  LIBS crawlerlab_robotlink crawlerlab_vcrawler Qt6::Core)
target_compile_definitions(robot_link_test PRIVATE
  CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}" CRAWLERLAB_FIRMWARE_LAB_ELF="${CRAWLERLAB_FIRMWARE_LAB_ELF}"
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
add_dependencies(robot_link_test crawlerlab-vcrawler crawlerlab-cli)

# robot flash: avrdude (-c arduino) into a blank virtual crawler through its STK500v1 programmer line.
# Debian's avrdude (scripts/setup.sh installs it) is what the command runs, so the test needs it.
find_program(CRAWLERLAB_AVRDUDE avrdude)
if(NOT CRAWLERLAB_AVRDUDE)
  message(FATAL_ERROR "the robot flash test needs avrdude (apt-get install avrdude; scripts/setup.sh)")
endif()
crawlerlab_add_test(robot_flash_test
  SOURCES robot_flash_test.cpp
  LIBS Qt6::Core)
target_include_directories(robot_flash_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(robot_flash_test PRIVATE CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>"
  CRAWLERLAB_FIRMWARE_10X10_HEX="${PROJECT_BINARY_DIR}/firmware/crawlerlab-firmware-10x10/crawlerlab-firmware-10x10.hex")
add_dependencies(robot_flash_test crawlerlab-vcrawler crawlerlab-cli)

# Remote mode: the serial-crawler plugin against crawlerlab-vcrawler, the qlearning plugin through the Runner.
crawlerlab_add_test(robot_remote_test
  SOURCES robot_remote_test.cpp
  LIBS crawlerlab_serial_crawler_environment crawlerlab_sdk Qt6::Core)
target_compile_definitions(robot_remote_test PRIVATE
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>" CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(robot_remote_test
  crawlerlab-vcrawler crawlerlab_serial_crawler crawlerlab_qlearning crawlerlab_valueiteration)

# The robot panel's monitoring link as a soak under 1 % drop and 1 % corruption (60 simulated seconds here;
# scripts/soak.sh runs an hour).
crawlerlab_add_test(robot_soak_test
  SOURCES robot_soak_test.cpp
  LIBS crawlerlab_robotlink crawlerlab_vcrawler Qt6::Core)
target_compile_definitions(robot_soak_test PRIVATE CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}")

# SPDX-License-Identifier: MIT
if(NOT CRAWLERLAB_BUILD_FIRMWARE)
  return()
endif()

# The host's robot link against the real firmware ELF: in-process on the simulated clock (deterministic), and
# end to end through crawlerlab-cli robot and crawlerlab-vcrawler on a pseudo-terminal.
crawlerlab_add_test(robot_link_test
  SOURCES robot_link_test.cpp robot_cli_test.cpp robot_lab_link_test.cpp robot_gait_time_test.cpp
    robot_cli_replies_test.cpp
  LIBS crawlerlab_robotlink crawlerlab_vcrawler Qt6::Core)
target_compile_definitions(robot_link_test PRIVATE
  CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}" CRAWLERLAB_FIRMWARE_LAB_ELF="${CRAWLERLAB_FIRMWARE_LAB_ELF}"
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
add_dependencies(robot_link_test crawlerlab-vcrawler crawlerlab-cli)

# Remote mode: the serial-crawler plugin against crawlerlab-vcrawler, the qlearning plugin through the Runner.
crawlerlab_add_test(robot_remote_test
  SOURCES robot_remote_test.cpp
  LIBS crawlerlab_serial_crawler_environment crawlerlab_sdk Qt6::Core)
target_compile_definitions(robot_remote_test PRIVATE
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>" CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(robot_remote_test
  crawlerlab-vcrawler crawlerlab_serial_crawler crawlerlab_qlearning crawlerlab_valueiteration)

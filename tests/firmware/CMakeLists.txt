# SPDX-License-Identifier: MIT
if(NOT CRAWLERLAB_BUILD_FIRMWARE)
  return()
endif()

# The firmware's logic on the fake HAL, and core's fixed-point learners against the float ones.
crawlerlab_add_test(firmware_logic_test
  SOURCES compact_exploration_test.cpp compact_learning_test.cpp firmware_logic_test.cpp
  LIBS crawlerlab_firmware_host)

# The real ELF in simavr: the protocol vectors, learning to crawl, the invert switch, garbage, the sweep's cycles.
crawlerlab_add_test(firmware_sim_test
  SOURCES firmware_gait_test.cpp firmware_sim_test.cpp
  LIBS crawlerlab_vcrawler)
target_compile_definitions(firmware_sim_test PRIVATE
  CRAWLERLAB_FIRMWARE_ELF="${CRAWLERLAB_FIRMWARE_ELF}" CRAWLERLAB_FIRMWARE_10X10_ELF="${CRAWLERLAB_FIRMWARE_10X10_ELF}"
  CRAWLERLAB_VCRAWLER="$<TARGET_FILE:crawlerlab-vcrawler>")
add_dependencies(firmware_sim_test crawlerlab-vcrawler)

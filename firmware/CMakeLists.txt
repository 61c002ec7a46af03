# SPDX-License-Identifier: MIT
# The robot firmware in the host build:
# - the ATmega32 images, built by avr-gcc with cmake/avr-toolchain.cmake as ExternalProjects of firmware/target:
#   crawlerlab-firmware.elf/.hex (5x5, the default robot) and crawlerlab-firmware-10x10.elf/.hex (the largest grid);
# - crawlerlab_firmware_host: the same firmware logic on the fake HAL, for tests/firmware;
# - crawlerlab-vcrawler (firmware/sim): the virtual crawler running the real ELF in simavr.
include(ExternalProject)

set(CRAWLERLAB_FIRMWARE_DIR ${PROJECT_BINARY_DIR}/firmware)

function(crawlerlab_add_firmware name rows cols)
  set(dir ${CRAWLERLAB_FIRMWARE_DIR}/${name})
  ExternalProject_Add(${name}
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/target
    BINARY_DIR ${dir}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-toolchain.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel -DCRAWLERLAB_FIRMWARE_ROWS=${rows} -DCRAWLERLAB_FIRMWARE_COLS=${cols}
               -DCRAWLERLAB_FIRMWARE_NAME=${name}
               # The robot's image has always been built warning-free; it stays so whatever the host build says.
               -DCRAWLERLAB_WERROR=ON
    # The sub-build tracks its own sources; always entering it is how edits in firmware/ or core/ rebuild it.
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${dir}/${name}.elf ${dir}/${name}.hex
    USES_TERMINAL_BUILD ON)
  # Every image is installed: the virtual crawler runs the .elf, crawlerlab-cli robot flash writes the .hex.
  install(FILES ${dir}/${name}.elf ${dir}/${name}.hex DESTINATION ${CRAWLERLAB_INSTALL_FIRMWAREDIR})
endfunction()

crawlerlab_add_firmware(crawlerlab-firmware 5 5)
crawlerlab_add_firmware(crawlerlab-firmware-10x10 10 10)
set(CRAWLERLAB_FIRMWARE_ELF ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware/crawlerlab-firmware.elf
    CACHE INTERNAL "The 5x5 firmware image")
set(CRAWLERLAB_FIRMWARE_10X10_ELF ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware-10x10/crawlerlab-firmware-10x10.elf
    CACHE INTERNAL "The 10x10 firmware image")

# The firmware's logic on the host, over the fake HAL (5x5 like the default robot).
add_library(crawlerlab_firmware_host STATIC
    app/learner.cpp app/table_writer.cpp app/robot.cpp app/robot_link.cpp hal/fake/fake_hal.cpp)
target_include_directories(crawlerlab_firmware_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_firmware_host PUBLIC crawlerlab_core)

add_subdirectory(sim)

# SPDX-License-Identifier: MIT
# The robot firmware in the host build:
# - the images, built by avr-gcc with cmake/avr-toolchain.cmake as ExternalProjects of firmware/target: for the
#   prototype's ATmega32 crawlerlab-firmware.elf/.hex (5x5, the default robot) and crawlerlab-firmware-10x10
#   (the largest grid), for the laboratory crawler's ATmega644P crawlerlab-firmware-lab and
#   crawlerlab-firmware-lab-10x10;
# - crawlerlab_firmware_host and crawlerlab_firmware_lab_host: the same firmware logic on the fake HAL, for
#   tests/firmware; crawlerlab_firmware_crc16_host: the prototype's without the CRC-32 frame check (an old robot);
# - crawlerlab-vcrawler (firmware/sim): the virtual crawler running the real ELF in simavr.
include(ExternalProject)

set(CRAWLERLAB_FIRMWARE_DIR ${PROJECT_BINARY_DIR}/firmware)

# crawlerlab_add_firmware(name rows cols board [HAL_CHECKS]): board is prototype (ATmega32) or lab (ATmega644P);
# HAL_CHECKS also builds the HAL's test images (firmware/target/CMakeLists.txt) as ${name}-uart-echo.elf and
# ${name}-q15-multiply.elf.
function(crawlerlab_add_firmware name rows cols board)
  cmake_parse_arguments(F "HAL_CHECKS" "" "" ${ARGN})
  if(board STREQUAL "lab")
    set(mcu atmega644p)
  elseif(board STREQUAL "prototype")
    set(mcu atmega32)
  else()
    message(FATAL_ERROR "crawlerlab_add_firmware: board is prototype or lab, not ${board}")
  endif()
  set(dir ${CRAWLERLAB_FIRMWARE_DIR}/${name})
  set(byproducts ${dir}/${name}.elf ${dir}/${name}.hex)
  if(F_HAL_CHECKS)
    list(APPEND byproducts ${dir}/${name}-uart-echo.elf ${dir}/${name}-q15-multiply.elf)
  endif()
  ExternalProject_Add(${name}
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/target
    BINARY_DIR ${dir}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-toolchain.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel -DCRAWLERLAB_FIRMWARE_ROWS=${rows} -DCRAWLERLAB_FIRMWARE_COLS=${cols}
               -DCRAWLERLAB_FIRMWARE_NAME=${name} -DCRAWLERLAB_FIRMWARE_BOARD=${board} -DAVR_MCU=${mcu}
               -DCRAWLERLAB_FIRMWARE_HAL_CHECKS=${F_HAL_CHECKS}
               # The robot's image has always been built warning-free; it stays so whatever the host build says.
               -DCRAWLERLAB_WERROR=ON
    # The sub-build tracks its own sources; always entering it is how edits in firmware/ or core/ rebuild it.
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${byproducts}
    USES_TERMINAL_BUILD ON)
  # Every image is installed: the virtual crawler runs the .elf, crawlerlab-cli robot flash writes the .hex.
  install(FILES ${dir}/${name}.elf ${dir}/${name}.hex DESTINATION ${CRAWLERLAB_INSTALL_FIRMWAREDIR})
endfunction()

crawlerlab_add_firmware(crawlerlab-firmware 5 5 prototype HAL_CHECKS)
crawlerlab_add_firmware(crawlerlab-firmware-10x10 10 10 prototype)
crawlerlab_add_firmware(crawlerlab-firmware-lab 5 5 lab HAL_CHECKS)
crawlerlab_add_firmware(crawlerlab-firmware-lab-10x10 10 10 lab)
set(CRAWLERLAB_FIRMWARE_ELF ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware/crawlerlab-firmware.elf
    CACHE INTERNAL "The 5x5 firmware image")
set(CRAWLERLAB_FIRMWARE_10X10_ELF ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware-10x10/crawlerlab-firmware-10x10.elf
    CACHE INTERNAL "The 10x10 firmware image")
set(CRAWLERLAB_FIRMWARE_LAB_ELF ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware-lab/crawlerlab-firmware-lab.elf
    CACHE INTERNAL "The lab robot's 5x5 firmware image")
set(CRAWLERLAB_FIRMWARE_LAB_10X10_ELF
    ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware-lab-10x10/crawlerlab-firmware-lab-10x10.elf
    CACHE INTERNAL "The lab robot's 10x10 firmware image")
# The HAL's test images (tests/firmware/avr) of each board: append -uart-echo.elf or -q15-multiply.elf.
set(CRAWLERLAB_HAL_CHECKS_PROTOTYPE ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware/crawlerlab-firmware
    CACHE INTERNAL "The prototype HAL's test images, without the image's suffix")
set(CRAWLERLAB_HAL_CHECKS_LAB ${CRAWLERLAB_FIRMWARE_DIR}/crawlerlab-firmware-lab/crawlerlab-firmware-lab
    CACHE INTERNAL "The lab HAL's test images, without the image's suffix")

# The firmware's logic on the host, over the fake HAL (5x5 like the default robot): the prototype's and the lab
# board's, which differ in their joints (firmware/app/joints.h).
set(firmware_logic app/learner.cpp app/table_writer.cpp app/robot.cpp app/robot_link.cpp hal/fake/fake_hal.cpp)
add_library(crawlerlab_firmware_host STATIC ${firmware_logic} app/pwm_joints.cpp)
add_library(crawlerlab_firmware_lab_host STATIC ${firmware_logic} app/servo_joints.cpp app/bus_exchange.cpp)
target_compile_definitions(crawlerlab_firmware_lab_host PUBLIC CRAWLER_LAB_BOARD=1)
# The prototype's logic as the firmware before the CRC-32 frame check answered: the host's fallback is tested on it.
add_library(crawlerlab_firmware_crc16_host STATIC ${firmware_logic} app/pwm_joints.cpp)
target_compile_definitions(crawlerlab_firmware_crc16_host PUBLIC CRAWLER_LINK_CRC32=0)
foreach(lib crawlerlab_firmware_host crawlerlab_firmware_lab_host crawlerlab_firmware_crc16_host)
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${lib} PUBLIC crawlerlab_core)
endforeach()

add_subdirectory(sim)

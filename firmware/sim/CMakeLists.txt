# SPDX-License-Identifier: MIT
# The virtual crawler: libsimavr runs the firmware ELF, core's kinematic crawler plays the body.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
find_package(Threads REQUIRED)

# The simulated AX-12 and the lab crawler's joint loads, without simavr: the firmware's host tests put the same
# servos on the fake HAL's bus.
add_library(crawlerlab_ax12_sim STATIC ax12_servo.cpp lab_crawler_load.cpp)
target_include_directories(crawlerlab_ax12_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_ax12_sim PUBLIC crawlerlab_core)

# The robot's MCU with its STK500v1 programmer (stk500_programmer.h: what avrdude -c arduino speaks).
add_library(crawlerlab_vcrawler STATIC virtual_crawler.cpp firmware_file.cpp lab_servo_bus.cpp gait_watch.cpp
                                        stk500_programmer.cpp simavr_log.cpp)
target_include_directories(crawlerlab_vcrawler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_vcrawler PUBLIC crawlerlab_ax12_sim crawlerlab_core PkgConfig::SIMAVR Threads::Threads)
# The firmware must exist before anything runs it.
add_dependencies(crawlerlab_vcrawler crawlerlab-firmware crawlerlab-firmware-10x10 crawlerlab-firmware-lab
                 crawlerlab-firmware-lab-10x10)

add_executable(crawlerlab-vcrawler main.cpp pty_bridge.cpp)
target_link_libraries(crawlerlab-vcrawler PRIVATE crawlerlab_vcrawler util)
# The default images: the installed ones, found from the program's own folder, else the build's.
target_compile_definitions(crawlerlab-vcrawler PRIVATE CRAWLERLAB_DEFAULT_FIRMWARE="${CRAWLERLAB_FIRMWARE_ELF}"
                                                       CRAWLERLAB_10X10_FIRMWARE="${CRAWLERLAB_FIRMWARE_10X10_ELF}"
                                                       CRAWLERLAB_LAB_FIRMWARE="${CRAWLERLAB_FIRMWARE_LAB_ELF}"
                                                       CRAWLERLAB_LAB_10X10_FIRMWARE="${CRAWLERLAB_FIRMWARE_LAB_10X10_ELF}"
                                                       CRAWLERLAB_BINDIR_TO_FIRMWAREDIR="${CRAWLERLAB_BINDIR_TO_FIRMWAREDIR}"
                                                       CRAWLERLAB_VERSION="${PROJECT_VERSION}")
install(TARGETS crawlerlab-vcrawler RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

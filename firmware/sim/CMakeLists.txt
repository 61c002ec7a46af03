# SPDX-License-Identifier: MIT
# The virtual crawler: libsimavr runs the firmware ELF, core's kinematic crawler plays the body.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr simavrparts)
find_package(Threads REQUIRED)

add_library(crawlerlab_vcrawler STATIC virtual_crawler.cpp gait_watch.cpp)
target_include_directories(crawlerlab_vcrawler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_vcrawler PUBLIC crawlerlab_core PkgConfig::SIMAVR Threads::Threads)
# The firmware must exist before anything runs it.
add_dependencies(crawlerlab_vcrawler crawlerlab-firmware crawlerlab-firmware-10x10)

add_executable(crawlerlab-vcrawler main.cpp)
target_link_libraries(crawlerlab-vcrawler PRIVATE crawlerlab_vcrawler util)
target_compile_definitions(crawlerlab-vcrawler PRIVATE CRAWLERLAB_DEFAULT_FIRMWARE="${CRAWLERLAB_FIRMWARE_ELF}")

# SPDX-License-Identifier: MIT
# The virtual crawler: libsimavr runs the firmware ELF, core's kinematic crawler plays the body.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
find_package(Threads REQUIRED)

add_library(crawlerlab_vcrawler STATIC virtual_crawler.cpp)
target_include_directories(crawlerlab_vcrawler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_vcrawler PUBLIC crawlerlab_core PkgConfig::SIMAVR Threads::Threads)
# The firmware must exist before anything runs it.
add_dependencies(crawlerlab_vcrawler crawlerlab-firmware crawlerlab-firmware-10x10)

add_executable(crawlerlab-vcrawler main.cpp)
target_link_libraries(crawlerlab-vcrawler PRIVATE crawlerlab_vcrawler util)
# The default image: the installed one, found from the program's own folder, else the build's.
target_compile_definitions(crawlerlab-vcrawler PRIVATE CRAWLERLAB_DEFAULT_FIRMWARE="${CRAWLERLAB_FIRMWARE_ELF}"
    CRAWLERLAB_BINDIR_TO_FIRMWAREDIR="${CRAWLERLAB_BINDIR_TO_FIRMWAREDIR}" CRAWLERLAB_VERSION="${PROJECT_VERSION}")
install(TARGETS crawlerlab-vcrawler RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(CrawlerLab VERSION 0.1.0 DESCRIPTION "A reinforcement-learning lab around the Crawler robot"
        LANGUAGES C CXX)

option(CRAWLERLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CRAWLERLAB_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CRAWLERLAB_AVR_CHECK "Compile core/ for the ATmega32 with avr-g++ (needs gcc-avr)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Every executable and plugin lands in one folder, so the CLI finds its plugins next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
set(CMAKE_AUTOMOC ON)

add_subdirectory(core)
add_subdirectory(sdk)
include(${PROJECT_SOURCE_DIR}/cmake/CrawlerLabPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(app)

if(CRAWLERLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRAWLERLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

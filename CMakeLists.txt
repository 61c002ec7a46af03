# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(CrawlerLab VERSION 0.1.0 DESCRIPTION "A reinforcement-learning lab around the Crawler robot"
        LANGUAGES C CXX)

option(CRAWLERLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CRAWLERLAB_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CRAWLERLAB_AVR_CHECK "Compile core/ for the ATmega32 with avr-g++ (needs gcc-avr)" ON)
option(CRAWLERLAB_BUILD_FIRMWARE "Build the ATmega32 firmware and the virtual crawler (needs gcc-avr, libsimavr-dev)" ON)
option(CRAWLERLAB_FUZZ "Build only the libFuzzer targets in fuzz/ (with clang++-14; scripts/fuzz.sh, docs/testing.md)" OFF)
option(CRAWLERLAB_PYTHON "Build the crawlerlab Python module (python/) and the python agent plugin (needs python3-dev, pybind11-dev, python3-numpy)" ON)
option(CRAWLERLAB_SANITIZE "Build every host target with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(CRAWLERLAB_BUILD_GUI "Build the crawlerlab workbench (Qt Widgets, Charts, Svg); OFF: core, SDK, plugins, CLI, firmware and the virtual crawler only" ON)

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
# Where `cmake --install` puts things (GNUInstallDirs: lib/ or Debian's lib/<multiarch>/ under /usr), and the
# same places relative to the executables, for their RPATH, for the plugin registry and for the firmware images
# the virtual crawler runs and crawlerlab-cli flashes.
include(GNUInstallDirs)
# The documentation goes where Debian keeps a package's: share/doc/PACKAGE, lowercase (GNUInstallDirs' DOCDIR
# would be share/doc/CrawlerLab, after the project's name).
set(CRAWLERLAB_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/crawlerlab)
set(CRAWLERLAB_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/crawlerlab/plugins)
# The robot's images are AVR code, the same on every host: lib/, not the multiarch libdir.
set(CRAWLERLAB_INSTALL_FIRMWAREDIR lib/crawlerlab/firmware)
file(RELATIVE_PATH CRAWLERLAB_BINDIR_TO_LIBDIR /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH CRAWLERLAB_BINDIR_TO_PLUGINDIR /${CMAKE_INSTALL_BINDIR} /${CRAWLERLAB_INSTALL_PLUGINDIR})
file(RELATIVE_PATH CRAWLERLAB_PLUGINDIR_TO_LIBDIR /${CRAWLERLAB_INSTALL_PLUGINDIR} /${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH CRAWLERLAB_BINDIR_TO_FIRMWAREDIR /${CMAKE_INSTALL_BINDIR} /${CRAWLERLAB_INSTALL_FIRMWAREDIR})
file(RELATIVE_PATH CRAWLERLAB_LIBDIR_TO_PLUGINDIR /${CMAKE_INSTALL_LIBDIR} /${CRAWLERLAB_INSTALL_PLUGINDIR})
# Every target below links the warning flags (cmake/Warnings.cmake); only in the build tree, never exported.
include(${PROJECT_SOURCE_DIR}/cmake/Warnings.cmake)
link_libraries($<BUILD_INTERFACE:crawlerlab_warnings>)
# The fuzz build is small and separate (build-fuzz/): core/, the sdk's world files, the session file parser
# and the fuzz targets, all with clang's sanitizers; nothing else.
if(CRAWLERLAB_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
# Qt Gui: the SDK's crawler painter (QPainter on QImage or a widget), for the GUI and crawlerlab-cli render.
# Widgets, Charts and Svg: the workbench, the experiments' charts and the picture exporter; a build without the GUI
# (for servers and lab machines without a display) has none of them, and crawlerlab-cli no render or experiment.
if(CRAWLERLAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts Svg)
else()
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
endif()
# Qt SerialPort: the robot link (robotlink/: crawlerlab-cli robot, the robot panel, the serial-crawler plugin).
find_package(Qt6 6.4 REQUIRED COMPONENTS SerialPort)
set(CMAKE_AUTOMOC ON)

if(CRAWLERLAB_SANITIZE)
  include(${PROJECT_SOURCE_DIR}/cmake/Sanitizers.cmake)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/PrecompiledHeaders.cmake)
if(CRAWLERLAB_PYTHON AND CRAWLERLAB_SANITIZE)
  # Debian's python3 and libpython are not built with AddressSanitizer: a sanitized _crawlerlab cannot be imported
  # into python3 (the ASan runtime must be loaded first), and the interpreter's own allocations, kept until exit,
  # would be LeakSanitizer reports in every test that embeds it (docs/sanitizers.md). The normal build tests them.
  message(STATUS "CRAWLERLAB_SANITIZE: the Python module and the python agent plugin are not built")
  set(CRAWLERLAB_PYTHON OFF)
endif()
if(CRAWLERLAB_PYTHON)
  # One interpreter for the module, the plugin, their tests and benchmarks. Python3_EXECUTABLE chooses it
  # (scripts/setup.sh names Debian's /usr/bin/python3, whose numpy and pytest the setup installs).
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed NumPy)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()
add_subdirectory(core)
add_subdirectory(sdk)
add_subdirectory(robotlink)
include(${PROJECT_SOURCE_DIR}/cmake/CrawlerLabPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(app)
if(CRAWLERLAB_PYTHON)
  add_subdirectory(python)
endif()
if(CRAWLERLAB_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()

# `cmake --install`: the CLI with its plugins, and the SDK as a CMake package (find_package(CrawlerLab):
# CrawlerLab::core, CrawlerLab::sdk and crawlerlab_add_plugin()) for out-of-tree plugins.
include(CMakePackageConfigHelpers)
set(CRAWLERLAB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/CrawlerLab)
# The Qt modules the sdk's interface links (Core, Gui, ...) are what the package must find_dependency().
get_target_property(sdk_interface crawlerlab_sdk INTERFACE_LINK_LIBRARIES)
list(FILTER sdk_interface INCLUDE REGEX "^Qt6::")
list(TRANSFORM sdk_interface REPLACE "^Qt6::" "")
set(CRAWLERLAB_QT_COMPONENTS Core ${sdk_interface})
list(REMOVE_DUPLICATES CRAWLERLAB_QT_COMPONENTS)
install(EXPORT CrawlerLabTargets NAMESPACE CrawlerLab:: DESTINATION ${CRAWLERLAB_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/CrawlerLabConfig.cmake.in ${PROJECT_BINARY_DIR}/CrawlerLabConfig.cmake
                              INSTALL_DESTINATION ${CRAWLERLAB_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the SDK.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CrawlerLabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CrawlerLabConfig.cmake ${PROJECT_BINARY_DIR}/CrawlerLabConfigVersion.cmake
              cmake/CrawlerLabPlugin.cmake DESTINATION ${CRAWLERLAB_INSTALL_CMAKEDIR})

if(CRAWLERLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRAWLERLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The desktop entry, icons, MIME types, AppStream metadata, man pages, documentation and the Debian package.
add_subdirectory(packaging)

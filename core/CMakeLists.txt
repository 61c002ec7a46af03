# SPDX-License-Identifier: MIT
# The freestanding core: C++14, no C++ standard library, no exceptions, no
# RTTI. Compiling it for the host with -nostdinc++ is the host half of the
# "freestanding" check; cmake/AvrCheck.cmake is the ATmega32 half.
set(CRAWLERLAB_CORE_SOURCES
    types.cpp
    rng.cpp
    grid_world.cpp
    best_actions.cpp
    bellman.cpp
    value_iteration.cpp
    divergence_proof.cpp
    deterministic_model.cpp
    policy_cycle.cpp
    exploration.cpp
    online_value_iteration.cpp
    q_learning.cpp
    sampling.cpp
    open_grid_sweep.cpp
    crawler_geometry.cpp
    crawler_surface.cpp
    crawler_kinematics.cpp)
# The robot link's codec (docs/protocol.md), shared by the firmware and the host.
list(APPEND CRAWLERLAB_CORE_SOURCES
    protocol/wire.cpp
    protocol/crc32.cpp
    protocol/frame_decoder.cpp
    protocol/messages.cpp
    protocol/message_builders.cpp
    protocol/table_transfer.cpp
    protocol/duplicate_filter.cpp)
# Dynamixel Protocol 1.0, the laboratory crawler's servo bus (its firmware and the simulated AX-12s).
list(APPEND CRAWLERLAB_CORE_SOURCES
    dynamixel/dynamixel_packet.cpp
    dynamixel/dynamixel_parser.cpp)
# Algorithm 1, Q-learning and their exploration in the robot's fixed-point form (the firmware's learners).
list(APPEND CRAWLERLAB_CORE_SOURCES compact_learning.cpp compact_exploration.cpp robot_gait.cpp)
list(TRANSFORM CRAWLERLAB_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(CRAWLERLAB_CORE_SOURCES ${CRAWLERLAB_CORE_SOURCES} PARENT_SCOPE)

add_library(crawlerlab_core STATIC ${CRAWLERLAB_CORE_SOURCES})
add_library(CrawlerLab::core ALIAS crawlerlab_core)
# The headers as a file set: `#include "core/q_learning.h"` reads the same in the tree, in the firmware's AVR
# build and installed (include/crawlerlab/core/).
file(GLOB_RECURSE core_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
get_filename_component(core_root ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
target_sources(crawlerlab_core PUBLIC FILE_SET HEADERS BASE_DIRS ${core_root} FILES ${core_headers})
set_target_properties(crawlerlab_core PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF EXPORT_NAME core)
target_compile_options(crawlerlab_core PRIVATE -nostdinc++ -fno-exceptions -fno-rtti -Wpedantic)
target_link_libraries(crawlerlab_core PUBLIC m)

if(CMAKE_CROSSCOMPILING)
  return()  # the firmware's AVR build (firmware/target) links the library; the checks and the install are the host's
endif()

# The plugins and the sdk are shared objects that link it.
set_target_properties(crawlerlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(CRAWLERLAB_AVR_CHECK)
  include(${PROJECT_SOURCE_DIR}/cmake/AvrCheck.cmake)
endif()

# Installed for out-of-tree plugins: the library in the CrawlerLabTargets export set and its headers.
include(GNUInstallDirs)
install(TARGETS crawlerlab_core EXPORT CrawlerLabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crawlerlab)

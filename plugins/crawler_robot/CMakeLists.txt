# SPDX-License-Identifier: MIT
# The simulated crawler, two plugins from one folder (a Qt plugin exports one factory):
# "crawler", the kinematic model of core/, and "crawler-table", the paper's reward-table simulator.
crawlerlab_add_plugin(crawlerlab_crawler
  SOURCES
    crawler_environment.cpp
    crawler_environment.h
    crawler_plugin.cpp
    crawler_plugin.h
    plugin.json
  INSTALL)

# The reward table is a grid world: it reuses the gridworld plugin's environment source.
crawlerlab_add_plugin(crawlerlab_crawler_table
  SOURCES
    crawler_table_plugin.cpp
    crawler_table_plugin.h
    crawler_table.json
    ${PROJECT_SOURCE_DIR}/plugins/gridworld/gridworld_environment.cpp
    ${PROJECT_SOURCE_DIR}/plugins/gridworld/gridworld_environment.h
  INSTALL)
target_include_directories(crawlerlab_crawler_table PRIVATE ${PROJECT_SOURCE_DIR}/plugins/gridworld)

# The host's end of the robot link (docs/protocol.md, docs/robot.md): the protocol logic over an abstract transport,
# and the Qt SerialPort transport. Static and position independent, for crawlerlab-cli now and a serial plugin later.
add_library(crawlerlab_robot_link STATIC
    link/robot_link.cpp link/robot_link.h link/robot_tables.cpp link/serial_transport.cpp link/serial_transport.h)
set_target_properties(crawlerlab_robot_link PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(crawlerlab_robot_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_robot_link PUBLIC crawlerlab_core Qt6::Core Qt6::SerialPort)
crawlerlab_precompile(crawlerlab_robot_link CORE)
target_compile_options(crawlerlab_robot_link PRIVATE -Wall -Wextra)

# Remote mode (docs/robot.md): the robot over its serial link as an environment, for any agent plugin.
crawlerlab_add_plugin(crawlerlab_serial_crawler
  SOURCES
    serial_crawler_environment.cpp
    serial_crawler_environment.h
    serial_crawler_plugin.cpp
    serial_crawler_plugin.h
    serial_crawler.json
  LIBS crawlerlab_robot_link
  INSTALL)

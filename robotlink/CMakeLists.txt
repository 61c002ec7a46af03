# SPDX-License-Identifier: MIT
# The host's end of the robot link (docs/protocol.md, docs/robot.md), the host twin of core/protocol/: the
# protocol logic over an abstract transport (RobotLink), the Qt SerialPort transport, and RobotMonitor, which
# runs the link on a thread of its own for the GUI's monitor mode. Qt Core and Qt SerialPort only, no widgets.
# Static and position independent: crawlerlab-cli robot, the GUI's robot panel and the serial-crawler plugin
# each link it.
add_library(crawlerlab_robotlink STATIC
    robot_link.cpp
    robot_link.h
    robot_monitor.cpp
    robot_monitor.h
    robot_tables.cpp
    serial_transport.cpp
    serial_transport.h
    servo_status.cpp
    servo_status.h
    table_json.cpp
    table_json.h)
set_target_properties(crawlerlab_robotlink PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(crawlerlab_robotlink PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_robotlink PUBLIC crawlerlab_core Qt6::Core Qt6::SerialPort)
crawlerlab_precompile(crawlerlab_robotlink CORE)

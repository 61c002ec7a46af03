# SPDX-License-Identifier: MIT
# zlib's crc32() is the independent reference for core's CRC-32 (protocol_crc32_test.cpp).
find_package(ZLIB REQUIRED)
crawlerlab_add_test(core_tests
  SOURCES
    rng_test.cpp
    rng_exploration_test.cpp
    grid_world_test.cpp
    value_iteration_test.cpp
    policy_cycle_test.cpp
    online_value_iteration_test.cpp
    q_learning_test.cpp
    exploration_rules_test.cpp
    scale_free_exploration_test.cpp
    crawler_kinematics_test.cpp
    crawler_surface_test.cpp
    protocol_codec_test.cpp
    protocol_messages_test.cpp
    protocol_vectors_test.cpp
    protocol_noise_test.cpp
    protocol_crc32_test.cpp
    dynamixel_packet_test.cpp
    dynamixel_parser_test.cpp
  LIBS crawlerlab_core ZLIB::ZLIB)

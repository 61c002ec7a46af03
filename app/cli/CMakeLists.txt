# SPDX-License-Identifier: MIT
add_executable(crawlerlab-cli
    main.cpp
    arguments.cpp
    command_table.cpp
    solve_command.cpp
    learn_command.cpp
    plugin_setup.cpp
    plugins_command.cpp
    render_command.cpp
    tabulate_command.cpp
    terminal_text.cpp
    world_text.cpp)
# experiment: seeds x values on a thread pool, charts exported offscreen.
target_sources(crawlerlab-cli PRIVATE experiment_command.cpp)
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_charts)
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_sdk crawlerlab_painting)
# learn runs on the plugins, so building the CLI builds them.
add_dependencies(crawlerlab-cli crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning)
add_dependencies(crawlerlab-cli crawlerlab_crawler crawlerlab_crawler_table)
install(TARGETS crawlerlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed CLI finds the installed libcrawlerlab-sdk.so in ../lib (and its plugins in ../lib/crawlerlab/plugins).
set_target_properties(crawlerlab-cli PROPERTIES INSTALL_RPATH "$ORIGIN/${CRAWLERLAB_BINDIR_TO_LIBDIR}")
# robot: the Crawler over its serial link (docs/robot.md).
target_sources(crawlerlab-cli PRIVATE robot_command.cpp robot_servos.cpp)
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_robotlink)
crawlerlab_precompile(crawlerlab-cli CORE)

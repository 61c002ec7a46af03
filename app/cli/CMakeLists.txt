# SPDX-License-Identifier: MIT
add_executable(crawlerlab-cli
    main.cpp
    arguments.cpp
    command_table.cpp
    solve_command.cpp
    learn_command.cpp
    plugin_setup.cpp
    plugin_supervisor.cpp
    plugin_supervisor.h
    plugins_command.cpp
    tabulate_command.cpp
    terminal_text.cpp
    world_text.cpp)
# render (pictures through the exporter, Qt Svg) and experiment (seeds x values on a thread pool, its report with
# charts, Qt Charts): a build without the GUI (CRAWLERLAB_BUILD_GUI=OFF) has neither library, nor these commands.
if(TARGET crawlerlab_charts)
  target_sources(crawlerlab-cli PRIVATE render_command.cpp experiment_command.cpp)
  target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_charts)
  target_compile_definitions(crawlerlab-cli PRIVATE CRAWLERLAB_CLI_PICTURES=1)
endif()
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_sdk crawlerlab_painting)
if(CRAWLERLAB_SANITIZE)
  # The watched command ends through exit() there, so that LeakSanitizer's check at exit runs (plugin_supervisor).
  target_compile_definitions(crawlerlab-cli PRIVATE CRAWLERLAB_SANITIZED_BUILD)
endif()
target_compile_definitions(crawlerlab-cli PRIVATE CRAWLERLAB_VERSION="${PROJECT_VERSION}")
# learn runs on the plugins, so building the CLI builds them.
add_dependencies(crawlerlab-cli crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning)
add_dependencies(crawlerlab-cli crawlerlab_crawler crawlerlab_crawler_table)
install(TARGETS crawlerlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed CLI finds the installed libcrawlerlab-sdk.so in ../lib (and its plugins in ../lib/crawlerlab/plugins).
set_target_properties(crawlerlab-cli PROPERTIES INSTALL_RPATH "$ORIGIN/${CRAWLERLAB_BINDIR_TO_LIBDIR}")
# grade: assignments run against a student's agent, each test in a grade-worker child (docs/grading.md).
target_sources(crawlerlab-cli PRIVATE grade_command.cpp)
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_grading)
# robot: the Crawler over its serial link (docs/robot.md).
target_sources(crawlerlab-cli PRIVATE robot_command.cpp robot_servos.cpp robot_table_file.cpp robot_flash.cpp flash_image.cpp)
# robot flash writes the installed firmware image, found from the program's folder like the virtual crawler's,
# else the one this build made.
target_compile_definitions(crawlerlab-cli PRIVATE CRAWLERLAB_BINDIR_TO_FIRMWAREDIR="${CRAWLERLAB_BINDIR_TO_FIRMWAREDIR}")
if(CRAWLERLAB_BUILD_FIRMWARE)
  target_compile_definitions(crawlerlab-cli PRIVATE CRAWLERLAB_BUILD_FIRMWARE_DIR="${PROJECT_BINARY_DIR}/firmware")
endif()
target_link_libraries(crawlerlab-cli PRIVATE crawlerlab_robotlink)
crawlerlab_precompile(crawlerlab-cli CORE)

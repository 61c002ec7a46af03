# SPDX-License-Identifier: MIT
# The plugin API: parameters, the registry against good and deliberately broken
# plugins, and learning through the in-tree plugins.

# The broken plugins live in a folder of their own, so only the tests point the registry at them.
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/test-plugins)

add_library(crawlerlab_test_not_a_plugin MODULE broken/not_a_plugin.cpp)
set_target_properties(crawlerlab_test_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
set(test_plugins crawlerlab_test_not_a_plugin)
foreach(kind good wrong_iid api_mismatch null_factory throwing missing_symbol duplicate_id)
  crawlerlab_add_plugin(crawlerlab_test_${kind}
    SOURCES broken/${kind}_plugin.cpp broken/${kind}.json broken/fake_agent.h
    OUTPUT_DIRECTORY ${test_plugin_dir})
  list(APPEND test_plugins crawlerlab_test_${kind})
endforeach()
# An agent that loads fine and breaks while it learns: the GUI's runner, the CLI and experiments all meet it.
crawlerlab_add_plugin(crawlerlab_test_faulty
  SOURCES broken/faulty_plugin.cpp broken/faulty.json broken/faulty_agent.h broken/fault_cases.h
  OUTPUT_DIRECTORY ${test_plugin_dir})
list(APPEND test_plugins crawlerlab_test_faulty)
crawlerlab_add_plugin(crawlerlab_test_faulty_environment
  SOURCES broken/faulty_environment_plugin.cpp broken/faulty_environment.json broken/faulty_environment.h
          broken/fault_cases.h
  OUTPUT_DIRECTORY ${test_plugin_dir})
list(APPEND test_plugins crawlerlab_test_faulty_environment)
# An agent whose id holds control characters, in a folder of its own (the registry tests count the others).
crawlerlab_add_plugin(crawlerlab_test_control_id
  SOURCES broken/control_id_plugin.cpp broken/control_id.json broken/faulty_agent.h
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/odd-plugins)

crawlerlab_add_test(plugin_tests
  SOURCES
    parameter_test.cpp
    registry_test.cpp
    plugin_learning_test.cpp
    runner_test.cpp
    runner_faults_test.cpp
    step_log_csv_test.cpp
    series_summary_test.cpp
    value_iteration_modes_test.cpp
    value_iteration_divergence_test.cpp
    exploration_plugin_test.cpp
    plugin_test_support.h
    agent_on_grid_world.h
  LIBS crawlerlab_sdk)
crawlerlab_precompile(plugin_tests CORE GTEST)
# The installed plugin folder as the install rules put it, seen from bin/ (lib/ or Debian's lib/<multiarch>/).
target_compile_definitions(plugin_tests PRIVATE CRAWLERLAB_TEST_INSTALLED_PLUGINDIR="../${CMAKE_INSTALL_LIBDIR}/crawlerlab/plugins")
target_compile_definitions(plugin_tests PRIVATE CRAWLERLAB_TEST_PLUGIN_DIR="${test_plugin_dir}"
                                                CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(plugin_tests crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning ${test_plugins})
add_dependencies(plugin_tests crawlerlab_crawler crawlerlab_crawler_table)
if(CRAWLERLAB_PYTHON)
  target_compile_definitions(plugin_tests PRIVATE CRAWLERLAB_WITH_PYTHON_AGENT)
  add_dependencies(plugin_tests crawlerlab_python_agent)
endif()

add_test(NAME plugins.HelperRejectsUnknownArguments
         COMMAND ${CMAKE_COMMAND} -DHELPER=${PROJECT_SOURCE_DIR}/cmake/CrawlerLabPlugin.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/helper_rejects_unknown_arguments.cmake)
set_tests_properties(plugins.HelperRejectsUnknownArguments PROPERTIES
                     PASS_REGULAR_EXPRESSION "crawlerlab_add_plugin\\(misspelt\\): unknown arguments SOURCE")
add_dependencies(plugin_tests crawlerlab_serial_crawler)

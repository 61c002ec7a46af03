# SPDX-License-Identifier: MIT
# Python: the python agent plugin through the runner (GoogleTest, in a process that started Python itself), and
# the crawlerlab module with pytest (python3-pytest), one ctest test per test file.
crawlerlab_add_test(python_agent_tests
  SOURCES
    python_agent_test.cpp
    python_runner_test.cpp
    python_test_main.cpp
    python_test_support.h
  LIBS crawlerlab_sdk Python3::Python)
# python_test_main.cpp has the main(), not gtest_main.
target_link_libraries(python_agent_tests PRIVATE GTest::gtest)
add_dependencies(python_agent_tests crawlerlab_python_agent crawlerlab_gridworld)

file(GLOB pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${pytest_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CRAWLERLAB_BINARY_DIR=${PROJECT_BINARY_DIR};CRAWLERLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=offscreen;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# SPDX-License-Identifier: MIT
# The layering of docs/architecture.md over the includes of the source tree: a new include that a folder may not
# make fails these tests with the file, the line and the rule.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.LayeringFollowsTheDesign
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
# What the compiler really read, from Ninja's dependency log: includes through include paths, macros and other
# headers, which no reading of the written directives can follow.
if(CMAKE_GENERATOR MATCHES "Ninja")
  add_test(NAME architecture.CompiledIncludesFollowTheDesign
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR}
                   --compiled ${CMAKE_BINARY_DIR})
endif()
# The check itself: trees with one include per broken rule, written and compiled, must fail with each named.
add_test(NAME architecture.LayeringCheckFindsEveryKindOfViolation
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_selftest.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${CMAKE_CURRENT_BINARY_DIR}/selftest)

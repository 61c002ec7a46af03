# SPDX-License-Identifier: MIT
# The neural V-function: the math (an Eigen MLP, its trainers, fitted value iteration) as a static library
# that tests/nnapprox and bench/nnapprox_bench.cpp use too, and the plugin glue around it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(crawlerlab_nnapprox_math STATIC
  fitted_value_iteration.cpp
  fitted_value_iteration.h
  mlp.h
  state_encoding.h
  trainers.h)
set_target_properties(crawlerlab_nnapprox_math PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(crawlerlab_nnapprox_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_nnapprox_math PUBLIC crawlerlab_core Eigen3::Eigen)
target_compile_features(crawlerlab_nnapprox_math PUBLIC cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(crawlerlab_nnapprox_math PRIVATE -Wall -Wextra)
endif()

crawlerlab_add_plugin(crawlerlab_nnapprox
  SOURCES
    nnapprox_agent.cpp
    nnapprox_agent.h
    nnapprox_plugin.cpp
    nnapprox_plugin.h
    plugin.json
  LIBS crawlerlab_nnapprox_math
  INSTALL)

# SPDX-License-Identifier: MIT
# crawlerlab_add_plugin(name SOURCES ... [LIBS ...] [OUTPUT_DIRECTORY dir])
#
# One CrawlerLab plugin: a Qt plugin module linked to the SDK, with its
# plugin.json found by moc next to the sources. In-tree, test and
# out-of-tree (student) plugins all use it. The module lands in
# ${PROJECT_BINARY_DIR}/bin/plugins unless OUTPUT_DIRECTORY says otherwise,
# which is where the registry looks next to the executables.
#
# A plain add_library(MODULE), not qt_add_plugin(): in Qt 6.4,
# qt_add_plugin(target CLASS_NAME X) silently drops the sources passed to it.
include_guard(GLOBAL)

function(crawlerlab_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY" "SOURCES;LIBS" ${ARGN})
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): unknown arguments ${P_UNPARSED_ARGUMENTS}")
  endif()
  if(P_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): no value for ${P_KEYWORDS_MISSING_VALUES}")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT P_OUTPUT_DIRECTORY)
    set(P_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/plugins)
  endif()
  if(NOT TARGET CrawlerLab::sdk)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): CrawlerLab::sdk is not defined "
                        "(in-tree: add sdk/ first; out of tree: find_package(CrawlerLab))")
  endif()

  add_library(${name} MODULE ${P_SOURCES})
  set_target_properties(${name} PROPERTIES
      AUTOMOC ON
      CXX_VISIBILITY_PRESET hidden
      LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIRECTORY})
  # moc reads plugin.json relative to the sources, and AUTOMOC reruns when it changes.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE CrawlerLab::sdk Qt6::Core ${P_LIBS})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endif()
endfunction()

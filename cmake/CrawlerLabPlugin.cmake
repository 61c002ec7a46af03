# SPDX-License-Identifier: MIT
# crawlerlab_add_plugin(name SOURCES ... [LIBS ...] [OUTPUT_DIRECTORY dir] [INSTALL])
#
# One CrawlerLab plugin: a Qt plugin module linked to the SDK, with its
# plugin.json found by moc next to the sources. In-tree, test and
# out-of-tree (student) plugins all use it; the installed CrawlerLabConfig.cmake
# includes this file, so find_package(CrawlerLab) provides it.
#
# In the CrawlerLab tree the module links crawlerlab_sdk and lands in
# ${CrawlerLab_BINARY_DIR}/bin/plugins, where the registry looks next to the
# executables. Out of tree it links the imported CrawlerLab::sdk and lands in
# the project's build folder (${PROJECT_BINARY_DIR}), which a student names in
# CRAWLERLAB_PLUGIN_PATH. OUTPUT_DIRECTORY overrides either. INSTALL installs
# the module into ${CRAWLERLAB_INSTALL_PLUGINDIR}: in the tree lib/crawlerlab/plugins
# of the install prefix; out of tree the plugin folder of the CrawlerLab that
# find_package() found (CrawlerLabConfig.cmake), where its programs search.
#
# A plain add_library(MODULE), not qt_add_plugin(): in Qt 6.4,
# qt_add_plugin(target CLASS_NAME X) silently drops the sources passed to it.
include_guard(GLOBAL)

# Relative to the install prefix; an installed CrawlerLab's registry looks there (lib/crawlerlab/plugins).
if(NOT DEFINED CRAWLERLAB_INSTALL_PLUGINDIR)
  include(GNUInstallDirs)
  set(CRAWLERLAB_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/crawlerlab/plugins)
endif()
if(NOT DEFINED CRAWLERLAB_PLUGINDIR_TO_LIBDIR)
  set(CRAWLERLAB_PLUGINDIR_TO_LIBDIR ../..)
endif()

function(crawlerlab_add_plugin name)
  cmake_parse_arguments(P "INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBS" ${ARGN})
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): unknown arguments ${P_UNPARSED_ARGUMENTS}")
  endif()
  if(P_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): no value for ${P_KEYWORDS_MISSING_VALUES}")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): SOURCES is required")
  endif()
  # The real target exists only in the CrawlerLab tree; an installed SDK is the imported CrawlerLab::sdk.
  if(TARGET crawlerlab_sdk)
    set(sdk crawlerlab_sdk)
    set(default_output ${CrawlerLab_BINARY_DIR}/bin/plugins)
  elseif(TARGET CrawlerLab::sdk)
    set(sdk CrawlerLab::sdk)
    set(default_output ${PROJECT_BINARY_DIR})
  else()
    message(FATAL_ERROR "crawlerlab_add_plugin(${name}): CrawlerLab::sdk is not defined "
                        "(in-tree: add sdk/ first; out of tree: find_package(CrawlerLab))")
  endif()
  if(NOT P_OUTPUT_DIRECTORY)
    set(P_OUTPUT_DIRECTORY ${default_output})
  endif()

  add_library(${name} MODULE ${P_SOURCES})
  set_target_properties(${name} PROPERTIES
      AUTOMOC ON
      CXX_VISIBILITY_PRESET hidden
      LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIRECTORY})
  # The sdk headers are C++17 (std::optional); a student's project need not say so itself.
  target_compile_features(${name} PRIVATE cxx_std_17)
  # moc reads plugin.json relative to the sources, and AUTOMOC reruns when it changes.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${sdk} Qt6::Core ${P_LIBS})
  # In the tree every target has the warning flags of cmake/Warnings.cmake; a student's project gets the same two.
  if(NOT TARGET crawlerlab_warnings AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endif()
  if(P_INSTALL)
    # lib/crawlerlab/plugins/ -> lib/, where libcrawlerlab-sdk.so is installed.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/${CRAWLERLAB_PLUGINDIR_TO_LIBDIR}")
    install(TARGETS ${name} LIBRARY DESTINATION ${CRAWLERLAB_INSTALL_PLUGINDIR})
  endif()
endfunction()

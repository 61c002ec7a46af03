# SPDX-License-Identifier: MIT
# The SDK: plugin API and runtime over core/, with Qt Core only (what a student's plugin links). Shared, so the
# application and every plugin use one copy of it. The crawler painter (Qt Gui) is its own target, painting/.
include(GNUInstallDirs)
add_library(crawlerlab_sdk SHARED
    atomic_save.cpp
    input_file.cpp
    json_duplicate_keys.cpp
    number_text.cpp
    planning.cpp
    random_world.cpp
    short_number.cpp
    world.cpp
    world_file.cpp
    world_json_read.cpp
    world_parse.cpp
    world_write.cpp)
add_library(CrawlerLab::sdk ALIAS crawlerlab_sdk)
# The SONAME carries the version the CMake package promises compatibility within (SameMinorVersion while 0.x):
# libcrawlerlab-sdk.so.0.1, so a plugin built against 0.1 never loads into a 0.2 that may differ.
set_target_properties(crawlerlab_sdk PROPERTIES EXPORT_NAME sdk OUTPUT_NAME crawlerlab-sdk
                                                VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_definitions(crawlerlab_sdk PRIVATE CRAWLERLAB_SDK_LIBRARY
    # Where an installed executable, or a program that has only this library (Python), finds the installed
    # plugins (GNUInstallDirs, the top-level CMakeLists.txt).
    CRAWLERLAB_BINDIR_TO_PLUGINDIR="${CRAWLERLAB_BINDIR_TO_PLUGINDIR}"
    CRAWLERLAB_LIBDIR_TO_PLUGINDIR="${CRAWLERLAB_LIBDIR_TO_PLUGINDIR}")
target_link_libraries(crawlerlab_sdk PUBLIC crawlerlab_core Qt6::Core)
crawlerlab_precompile(crawlerlab_sdk CORE)

# The presets travel inside the library, so "preset:NAME" works wherever it is installed.
file(GLOB preset_files RELATIVE ${PROJECT_SOURCE_DIR}/worlds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.world.json)
set(preset_paths ${preset_files})
list(TRANSFORM preset_paths PREPEND ${PROJECT_SOURCE_DIR}/worlds/)
foreach(f ${preset_files})
  set_source_files_properties(${PROJECT_SOURCE_DIR}/worlds/${f} PROPERTIES QT_RESOURCE_ALIAS ${f})
endforeach()
qt_add_resources(crawlerlab_sdk crawlerlab_presets PREFIX /crawlerlab/worlds FILES ${preset_paths})

# The plugin API: interfaces, parameter descriptions and the registry.
target_sources(crawlerlab_sdk PRIVATE
    plugin/agent.h
    plugin/environment.h
    plugin/exploration_parameters.h
    plugin/parameter.cpp
    plugin/parameter.h
    plugin/plugin_api.h
    plugin/plugin_call_board.cpp
    plugin/plugin_call_board.h
    plugin/plugin_choice.cpp
    plugin/plugin_choice.h
    plugin/plugin_factory.cpp
    plugin/plugin_factory.h
    plugin/registry.cpp
    plugin/registry.h
    plugin/run_stopped.h
    plugin/script_agent.h
    runner/metric_log.cpp
    runner/metric_log.h
    runner/runner.cpp
    runner/runner.h
    runner/runner_worker.cpp
    runner/series_summary.cpp
    runner/series_summary.h
    runner/step_log_csv.cpp
    runner/step_log_csv.h
    runner/stepper.cpp
    runner/stepper_between.cpp
    runner/stepper.h
    plugin/environment_animation.h)

# The translations (translations/*.ts, docs/user-guide.md "Translating CrawlerLab"): compiled by lrelease at
# build time and embedded under :/crawlerlab/i18n, so the GUI, the CLI and the plugins find them installed or not.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
target_sources(crawlerlab_sdk PRIVATE translation.cpp translation.h)
file(GLOB ts_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/crawlerlab_*.ts)
qt_add_lrelease(crawlerlab_sdk TS_FILES ${ts_files} QM_FILES_OUTPUT_VARIABLE qm_files)
qt_add_resources(crawlerlab_sdk crawlerlab_translations PREFIX /crawlerlab/i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                 FILES ${qm_files})
# `cmake --build build --target crawlerlab_lupdate` refreshes the .ts files from the sources; the test
# translations.GermanIsComplete runs the same lupdate on a copy. -I: lupdate must read the headers to see
# that MainWindow is crawlerlab::gui::MainWindow, the context tr() uses at run time.
set(CRAWLERLAB_LUPDATE_ARGS -I ${PROJECT_SOURCE_DIR} -locations relative -no-obsolete
    ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/sdk ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/robotlink
    CACHE INTERNAL "lupdate's options and inputs")
add_custom_target(crawlerlab_lupdate COMMAND Qt6::lupdate ${CRAWLERLAB_LUPDATE_ARGS} -ts ${ts_files}
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)

# Installed for out-of-tree plugins (docs/plugin-tutorial.md): the library in the CrawlerLabTargets export
# set, its headers as a file set under include/crawlerlab/sdk, so that `#include "sdk/plugin/agent.h"` reads the
# same in and out of the tree. The headers need C++17.
target_compile_features(crawlerlab_sdk PUBLIC cxx_std_17)
file(GLOB sdk_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.h)
target_sources(crawlerlab_sdk PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${sdk_headers})
install(TARGETS crawlerlab_sdk EXPORT CrawlerLabTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crawlerlab)
# The static libraries beside it, which the in-tree targets link and the installed SDK does not carry.
add_subdirectory(gridworld)
if(TARGET Qt6::Gui)  # the fuzz build has Qt Core only, a build without the GUI perhaps no Qt Gui
  add_subdirectory(painting)
endif()

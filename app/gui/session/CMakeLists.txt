# SPDX-License-Identifier: MIT
# Session files on their own, with Qt Core and the sdk only: the session fuzz target (fuzz/) links the same
# parser without any widget (the fuzz build has no Qt Widgets and stops after this library).
add_library(crawlerlab_session_file STATIC session_choice.h session_file.cpp session_file.h)
target_include_directories(crawlerlab_session_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_session_file PUBLIC crawlerlab_sdk Qt6::Core)
if(CRAWLERLAB_FUZZ)
  return()
endif()

# The learning session the window runs (plugins, choice, runner) and File > Save / Open session.
add_library(crawlerlab_gui_session STATIC learning_session.cpp learning_session.h session_files.cpp session_files.h)
target_link_libraries(crawlerlab_gui_session PUBLIC crawlerlab_session_file crawlerlab_gui_world Qt6::Widgets)
crawlerlab_precompile_from(crawlerlab_gui_session crawlerlab_gui_world)

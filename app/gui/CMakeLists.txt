# SPDX-License-Identifier: MIT
# The crawlerlab GUI, in rooms: each folder is a static library, and they depend on each other one way only,
# from the bottom up:
#   painting  how grid cells are drawn: the colour map, the value table's and the reward editor's cells
#   world     the edited world: its document with undo, the reward and world editor, its files and autosave
#   session   what a run is made of, the learning session that runs it, and session files
#   run       the run's views: setup panel, value table, run controls, parameter editor, learning curves
#   robot     the robot view and the robot link panel (monitor mode)
#   reports   File > Export and Run > Experiment
#   window    the main window, which composes the rooms, and what starts it (options, language, screenshots)
# Everything but main() is a library, so the GUI tests drive the same widgets.
add_subdirectory(painting)
add_subdirectory(world)
add_subdirectory(session)
add_subdirectory(run)
add_subdirectory(robot)
add_subdirectory(reports)
add_subdirectory(window)

add_executable(crawlerlab main.cpp)
target_link_libraries(crawlerlab PRIVATE crawlerlab_gui)
# The default start needs the grid world and value iteration; building the GUI builds the in-tree plugins.
add_dependencies(crawlerlab crawlerlab_gridworld crawlerlab_valueiteration crawlerlab_qlearning crawlerlab_crawler
                 crawlerlab_crawler_table)
install(TARGETS crawlerlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(crawlerlab PRIVATE CRAWLERLAB_VERSION="${PROJECT_VERSION}")
# The installed window finds the installed libcrawlerlab-sdk.so in its libdir, as crawlerlab-cli does.
set_target_properties(crawlerlab PROPERTIES INSTALL_RPATH "$ORIGIN/${CRAWLERLAB_BINDIR_TO_LIBDIR}")
# The user guide and its pictures, which Help > User guide opens, are installed with the rest of docs/
# (packaging/CMakeLists.txt), once.

# SPDX-License-Identifier: MIT
add_subdirectory(experiment)
add_subdirectory(grading)
# The picture exporter (Qt Gui, Svg) and the charts (Qt Charts, Widgets) serve the GUI and the CLI's experiment
# charts; a build without the GUI has neither, and crawlerlab-cli experiment then writes its data only.
if(CRAWLERLAB_BUILD_GUI)
  add_subdirectory(export)
  add_subdirectory(charts)
endif()
add_subdirectory(cli)
if(CRAWLERLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()

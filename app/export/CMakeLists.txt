# SPDX-License-Identifier: MIT
# One picture exporter (PNG, SVG, PDF, saved atomically) for whatever paints itself: the experiment charts of
# crawlerlab-cli and the GUI (app/charts) and the GUI's widgets (app/gui/reports).
add_library(crawlerlab_export STATIC picture_export.cpp picture_export.h)
target_include_directories(crawlerlab_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_export PUBLIC crawlerlab_sdk Qt6::Gui PRIVATE Qt6::Svg)

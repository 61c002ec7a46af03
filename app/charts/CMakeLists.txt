# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Charts of experiments (Qt Charts) and their export to PNG, SVG and PDF (app/export), for crawlerlab-cli and
# the GUI.
# Qt Charts headers compile slowly: one chart per translation unit.
add_library(crawlerlab_charts STATIC
    chart_export.cpp
    chart_export.h
    experiment_report.cpp
    experiment_report.h
    experiment_charts.h
    learning_curve_chart.cpp
    nice_axis.cpp
    nice_axis.h
    summary_chart.cpp)
target_include_directories(crawlerlab_charts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab_charts PUBLIC crawlerlab_experiment crawlerlab_export Qt6::Charts Qt6::Widgets)
crawlerlab_precompile(crawlerlab_charts WIDGETS)

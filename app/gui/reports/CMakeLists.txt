# SPDX-License-Identifier: MIT
# What goes into reports: File > Export (the value table and the curves as pictures, the metrics, the policy)
# and Run > Experiment (a sweep over values x seeds on every core, with its charts).
add_library(crawlerlab_gui_reports STATIC
    experiment_dialog.cpp
    experiment_dialog.h
    experiment_job.cpp
    experiment_job.h
    exports.cpp
    exports.h)
target_link_libraries(crawlerlab_gui_reports PUBLIC crawlerlab_gui_run crawlerlab_gui_session crawlerlab_export
                                                    crawlerlab_charts crawlerlab_experiment Qt6::Widgets Qt6::Charts)
crawlerlab_precompile_from(crawlerlab_gui_reports crawlerlab_gui_world)

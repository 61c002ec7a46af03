# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Experiments: a spec file, its runs over seeds x values on a thread pool, the results and their CSV/JSON
# exports. A static library over the sdk that the CLI, the GUI, the tests and the benchmarks link (like
# app/charts, what both applications share); out-of-tree plugins never need it, so it is not installed.
add_library(crawlerlab_experiment STATIC
    experiment_export.cpp
    experiment_export.h
    experiment_results.cpp
    experiment_results.h
    experiment_runner.cpp
    experiment_runner.h
    experiment_spec.cpp
    experiment_spec.h)
target_link_libraries(crawlerlab_experiment PUBLIC crawlerlab_sdk)
crawlerlab_precompile(crawlerlab_experiment CORE)

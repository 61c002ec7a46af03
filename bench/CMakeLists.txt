# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Google Benchmark programs. Each links one main (ratio_main.cpp) that prints,
# after the console table, every rate as a ratio against a baseline measured
# in the same run: the build machines are shared, absolute rates drift.
find_package(benchmark 1.7 REQUIRED)

add_library(crawlerlab_bench_main STATIC ratio_main.cpp)
target_link_libraries(crawlerlab_bench_main PUBLIC benchmark::benchmark)

function(crawlerlab_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE crawlerlab_bench_main crawlerlab_core)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # -O2, not the Release default -O3: the figures should not hinge on
  # aggressive unrolling in the harness. Target options come after
  # CMAKE_CXX_FLAGS_<CONFIG> on the command line, so this one wins.
  target_compile_options(${name} PRIVATE -O2)
endfunction()

crawlerlab_add_bench(crawlerlab_bench_sweep sweep_bench.cpp read_baseline_bench.cpp)
crawlerlab_add_bench(crawlerlab_bench_agents online_vi_bench.cpp q_learning_bench.cpp rng_baseline_bench.cpp)

# The runner against a bare loop over the same plugins: the SDK's overhead per step.
crawlerlab_add_bench(crawlerlab_bench_runner runner_bench.cpp)
target_link_libraries(crawlerlab_bench_runner PRIVATE crawlerlab_sdk)
target_compile_definitions(crawlerlab_bench_runner PRIVATE CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(crawlerlab_bench_runner crawlerlab_gridworld crawlerlab_valueiteration)
crawlerlab_add_bench(crawlerlab_bench_sample_efficiency sample_efficiency_bench.cpp)

# The neural V-function's trainers: time per epoch and epochs to an error, backprop as the baseline of RPROP.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
crawlerlab_add_bench(crawlerlab_bench_nnapprox nnapprox_bench.cpp)
target_link_libraries(crawlerlab_bench_nnapprox PRIVATE crawlerlab_nnapprox_math)

# A 100-seed x 5-value experiment on 1 and 2 threads against a bare loop over the same plugins.
crawlerlab_add_bench(crawlerlab_bench_experiment experiment_bench.cpp)
target_link_libraries(crawlerlab_bench_experiment PRIVATE crawlerlab_experiment)
target_compile_definitions(crawlerlab_bench_experiment PRIVATE CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
add_dependencies(crawlerlab_bench_experiment crawlerlab_gridworld crawlerlab_valueiteration)

# A Python agent (the template's Q-learning) through the runner against a plain Python loop over the crawlerlab
# module's environment with the same agent class.
if(CRAWLERLAB_PYTHON)
  crawlerlab_add_bench(crawlerlab_bench_python python_agent_bench.cpp)
  target_link_libraries(crawlerlab_bench_python PRIVATE crawlerlab_sdk Python3::Python)
  target_compile_definitions(crawlerlab_bench_python PRIVATE
      CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins" CRAWLERLAB_PYTHON_DIR="${PROJECT_BINARY_DIR}/python"
      CRAWLERLAB_TEMPLATE="${PROJECT_SOURCE_DIR}/templates/python-agent/q_learning_agent.py")
  add_dependencies(crawlerlab_bench_python crawlerlab_gridworld crawlerlab_python_agent crawlerlab_python)
endif()

# The frame check under byte corruption: simulated on the frames of a robot-panel refresh, and derived from the
# check's linearity (docs/protocol.md, "Frame check"). A plain program: its figure is a count, not a time.
add_executable(crawlerlab_bench_frame_check frame_check_noise.cpp frame_check_analysis.cpp)
target_link_libraries(crawlerlab_bench_frame_check PRIVATE crawlerlab_core)
target_include_directories(crawlerlab_bench_frame_check PRIVATE ${PROJECT_SOURCE_DIR})

# The workbench's repaint rate and learning speed at full speed, each against a baseline in the same run (a timed
# run's repaint rate, a headless runner): the window in its real event loop on Qt's offscreen platform.
if(CRAWLERLAB_BUILD_GUI)
  crawlerlab_add_bench(crawlerlab_bench_window window_frames_bench.cpp)
  target_link_libraries(crawlerlab_bench_window PRIVATE crawlerlab_gui)
  target_compile_definitions(crawlerlab_bench_window PRIVATE CRAWLERLAB_PLUGIN_DIR="${PROJECT_BINARY_DIR}/bin/plugins")
  add_dependencies(crawlerlab_bench_window crawlerlab_gridworld crawlerlab_valueiteration)
  # The value table's paint time for a 400x400 world against the crawler's 5x5 one.
  crawlerlab_add_bench(crawlerlab_bench_table_paint value_table_paint_bench.cpp)
  target_link_libraries(crawlerlab_bench_table_paint PRIVATE crawlerlab_gui)
endif()

# The grid search over the scale-free counter rule's parameters on the tuning seeds (docs/performance.md).
# A plain program, not a Google Benchmark: it prints step counts, not rates.
add_executable(crawlerlab_bench_exploration_search exploration_search.cpp)
target_link_libraries(crawlerlab_bench_exploration_search PRIVATE crawlerlab_core)
target_include_directories(crawlerlab_bench_exploration_search PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(crawlerlab_bench_exploration_search PRIVATE -O2)

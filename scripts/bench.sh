#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
# Builds the benchmark programs in their own build directory and runs them
# with the settings docs/performance.md quotes. Each program ends with a
# table of ratios against the baseline measured in the same run.
#   scripts/bench.sh [repetitions] [min_time_seconds]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-bench"
reps=${1:-5}
min_time=${2:-0.2}

cmake -S "$root" -B "$build" -G Ninja -DCRAWLERLAB_BUILD_TESTS=OFF >/dev/null
# Only the benchmark targets (and the plugins the runner benchmark loads), not the GUI.
ninja -C "$build" -j2 crawlerlab_bench_sweep crawlerlab_bench_agents crawlerlab_bench_runner >/dev/null

echo "nproc: $(nproc)"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
for program in crawlerlab_bench_sweep crawlerlab_bench_agents crawlerlab_bench_runner; do
    echo
    echo "## $program"
    # Random interleaving puts repetition k of every benchmark in one round,
    # so a ratio compares two measurements taken close together in time.
    "$build/bin/$program" --benchmark_min_time="$min_time" --benchmark_repetitions="$reps" \
        --benchmark_enable_random_interleaving=true \
        --benchmark_color=false | sed -n '/^| benchmark/,$p'
done

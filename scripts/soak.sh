#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The soaks of monitor mode under 1 % drop and 1 % corruption, R and V checked against the robot's true tables,
# VmRSS after the warm-up against the end (docs/testing.md has the figures):
#   - the window's (tests/gui/robot_panel_soak_test.cpp): the robot panel in MainWindow, offscreen, its
#     "Download R and V every refresh" clicked on, connected to crawlerlab-vcrawler --speed max;
#   - the link's (tests/robot/robot_soak_test.cpp): RobotLink on the virtual crawler in-process.
# Builds the two tests in ./build (or $BUILD_DIR).
#   [SOAK_SPEED=FACTOR] scripts/soak.sh [SIMULATED_SECONDS]   (default 3600: one simulated hour; the
#   window's crawler at --speed max unless SOAK_SPEED is given)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-3600}
build_dir=${BUILD_DIR:-build}
cmake --build "$build_dir" -j2 --target gui_robot_soak_tests robot_soak_test > /dev/null
start=$(date +%s)
CRAWLERLAB_SOAK_SECONDS="$seconds" CRAWLERLAB_SOAK_SPEED="${SOAK_SPEED:-max}" QT_QPA_PLATFORM=offscreen \
    "$build_dir/bin/gui_robot_soak_tests" --gtest_brief=1
echo "soak: the window's, $seconds simulated seconds, took $(( $(date +%s) - start )) s of wall time"
start=$(date +%s)
CRAWLERLAB_SOAK_SECONDS="$seconds" "$build_dir/bin/robot_soak_test" --gtest_brief=1
echo "soak: the link's, $seconds simulated seconds, took $(( $(date +%s) - start )) s of wall time"

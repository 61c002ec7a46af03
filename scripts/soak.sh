#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The soak of the robot panel's monitoring link (tests/robot/robot_soak_test.cpp): the virtual crawler at full
# simulated speed under 1 % drop and 1 % corruption, R and V downloaded and checked against the robot's true
# tables on every refresh, VmRSS after the warm-up against the end. Builds the test in ./build (or $BUILD_DIR).
#   scripts/soak.sh [SIMULATED_SECONDS]      (default 3600: one simulated hour; docs/testing.md has the figures)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-3600}
build_dir=${BUILD_DIR:-build}
cmake --build "$build_dir" -j2 --target robot_soak_test > /dev/null
start=$(date +%s)
CRAWLERLAB_SOAK_SECONDS="$seconds" "$build_dir/bin/robot_soak_test" --gtest_brief=1
echo "soak: $seconds simulated seconds took $(( $(date +%s) - start )) s of wall time"

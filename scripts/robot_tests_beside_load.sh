#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The two virtual-robot tests that once failed beside another test, each run ROUNDS times (20 by default) while
# a busy test runs beside them the whole time: another virtual-robot test that starts and kills crawlers (the
# kind of neighbour that took the killed robot's pseudo-terminal number) in a loop. Any failure fails the script.
#   scripts/robot_tests_beside_load.sh [BUILD_DIR] [ROUNDS]    (BUILD_DIR: build-asan by default)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-asan}
rounds=${2:-20}
bin=$build_dir/bin
for t in robot_remote_test gui_tests robot_link_test; do
  [[ -x $bin/$t ]] || { echo "robot_tests_beside_load: $bin/$t is missing: build $build_dir first" >&2; exit 2; }
done
log=$(mktemp -d)
trap 'kill "$busy" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$log"' EXIT

# The neighbour: every RobotCli test (crawlers started, killed mid-transfer, started again), over and over.
( while true; do "$bin/robot_link_test" --gtest_filter='RobotCli.*' >>"$log/busy.txt" 2>&1 || echo "busy test failed" >>"$log/busy.txt"; done ) &
busy=$!

failed=0
run() {  # name binary filter
  local name=$1 binary=$2 filter=$3
  for ((i = 1; i <= rounds; ++i)); do
    if ! QT_QPA_PLATFORM=offscreen "$bin/$binary" --gtest_filter="$filter" >"$log/$name.$i.txt" 2>&1; then
      echo "$name: round $i failed:"; grep -E -A4 "Failure" "$log/$name.$i.txt" | head -40
      return 1
    fi
  done
  echo "$name: $rounds of $rounds passed"
}
run killing robot_remote_test 'RobotRemote.KillingTheRobotSaysDisconnectedAndItReconnectsOnTheSamePath' &
a=$!
run telemetry gui_tests 'RobotPanelTest.TelemetryMovesTheCounterChartAndTheShownRewards' &
b=$!
wait "$a" || failed=1
wait "$b" || failed=1
exit "$failed"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (fuzz/, with clang++-14 into ./build-fuzz or $FUZZ_BUILD_DIR) and runs each
# for SECONDS (default 30) on a scratch copy of its seed corpus fuzz/corpus/<target>, plus the regression
# inputs in tests/data/fuzz-regressions/<target>; the repository stays untouched. Prints each target's
# exec count and corpus growth; exits non-zero if any target crashed, leaked or timed out, and then keeps
# the crashing input under build-fuzz/fuzz-artifacts/<target>/ (docs/testing.md: reproducing a crash).
#   scripts/fuzz.sh [SECONDS]
#   FUZZ_TARGETS="protocol" FUZZ_WORK_DIR=/tmp/fuzz scripts/fuzz.sh 3600   (one target, corpus and log kept)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-30}
read -r -a targets <<< "${FUZZ_TARGETS:-world_file session_file protocol dynamixel}"
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build_dir" -G Ninja -DCRAWLERLAB_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 "${launcher[@]}" > /dev/null
cmake --build "$build_dir" -j "$(nproc)" > /dev/null

# FUZZ_WORK_DIR keeps the grown corpora and the full libFuzzer logs (for long runs); by default they go.
if [ -n "${FUZZ_WORK_DIR:-}" ]; then
  scratch=$FUZZ_WORK_DIR
  mkdir -p "$scratch"
else
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
fi
status=0
for t in "${targets[@]}"; do
  fuzzer="$build_dir/bin/${t}_fuzzer"
  if [ ! -x "$fuzzer" ]; then
    echo "fuzz: unknown target '$t' (known: world_file session_file protocol dynamixel)" >&2
    exit 2
  fi
  work="$scratch/$t"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -n fuzz/corpus/"$t"/* "$work/corpus/"
  seeds=$(find "$work/corpus" -type f | wc -l)
  flags=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
         -artifact_prefix="$work/artifacts/")
  if [ -f "fuzz/$t.dict" ]; then flags+=("-dict=fuzz/$t.dict"); fi
  # Regression inputs are read but never written: libFuzzer adds new inputs to the first folder only.
  folders=("$work/corpus")
  if [ -d "tests/data/fuzz-regressions/$t" ]; then folders+=("tests/data/fuzz-regressions/$t"); fi
  log="$work/log"
  if "$fuzzer" "${flags[@]}" "${folders[@]}" > "$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
    mkdir -p "$build_dir/fuzz-artifacts/$t"
    cp "$work"/artifacts/* "$build_dir/fuzz-artifacts/$t/" 2> /dev/null || true
    echo "fuzz: $t: the failing input is kept in $build_dir/fuzz-artifacts/$t/" >&2
    grep -E "ERROR|SUMMARY|runtime error|_fuzzer: |Test unit written" "$log" | head -20 >&2 || tail -30 "$log" >&2
  fi
  done_line=$(grep -Eo "Done [0-9]+ runs in [0-9]+ second\(s\)" "$log" || echo "no 'Done' line (stopped early)")
  corpus=$(find "$work/corpus" -type f | wc -l)
  echo "fuzz: $t: $result: $done_line; corpus $seeds -> $corpus inputs"
done
exit "$status"

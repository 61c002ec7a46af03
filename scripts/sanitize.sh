#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite in an AddressSanitizer + UndefinedBehaviorSanitizer build (docs/sanitizers.md).
# Configures ./build-asan (or $ASAN_BUILD_DIR) with -DCRAWLERLAB_SANITIZE=ON, builds it (through ccache when it is
# installed) and runs every ctest there. Needs only what scripts/setup.sh installs; never reads ./build.
# Any sanitizer report fails the test it happens in: ASan and UBSan abort, LeakSanitizer fails the exit code.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=${ASAN_BUILD_DIR:-build-asan}

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# halt_on_error/abort_on_error: the first report ends the process with a non-zero status, so the test fails.
# detect_leaks: LeakSanitizer at exit; only the library leaks listed (and explained) in lsan.supp are ignored.
# detect_stack_use_after_return: catches pointers to dead stack frames as well.
# strict_string_checks, check_initialization_order: the extra checks that cost little.
# These variables also reach the test binaries that gtest_discover_tests runs during the build, and every
# program a test starts (crawlerlab-cli, crawlerlab-vcrawler), which are sanitized too.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:\
strict_string_checks=1:check_initialization_order=1:strict_init_order=1:print_summary=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=1"

# Benchmarks are not tests and would only cost build time here.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRAWLERLAB_SANITIZE=ON \
      -DCRAWLERLAB_BUILD_BENCH=OFF "${launcher[@]}" ${CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j "${CTEST_JOBS:-$(nproc)}" "$@"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every test, as CI runs it (.ci/run): install and build (scripts/setup.sh), the whole suite, the whole suite
# again in an AddressSanitizer + UndefinedBehaviorSanitizer build (scripts/sanitize.sh), and each libFuzzer
# target for a short time (scripts/fuzz.sh; FUZZ_SECONDS per target, 30 by default).
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s (%s)\n' "$1" "$(date +%H:%M:%S)"; }

step "install and build"
./scripts/setup.sh
step "tests"
ctest --test-dir build --output-on-failure -j2
step "tests under AddressSanitizer and UndefinedBehaviorSanitizer"
./scripts/sanitize.sh
step "fuzzing, ${FUZZ_SECONDS:-30} s per target"
./scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
step "all passed"

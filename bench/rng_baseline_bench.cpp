// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The calibration for the step-rate benchmarks: raw core::Rng::next() calls
// per second, the cheapest out-of-line core call every agent step makes at
// least once. A step rate divided by this rate says how many RNG draws' worth
// of time one step costs, a figure that survives a busy machine.
#include <benchmark/benchmark.h>

#include "core/rng.h"

namespace {

void BM_RngBaseline(benchmark::State& state) {
    crawlerlab::core::Rng rng(7);
    for (auto _ : state) {
        const uint32_t x = rng.next();
        benchmark::DoNotOptimize(x);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

BENCHMARK(BM_RngBaseline);

}  // namespace

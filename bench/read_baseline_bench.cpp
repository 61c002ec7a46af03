// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The bandwidth baseline for the sweeps: a plain read (sum) of exactly the
// bytes a sweep of the same grid is charged with (kSweepBytesPerCell per
// cell), from one buffer of that size. At 5x5 that is L1, at 1024x1024 it
// is 25 MiB, beyond what one core's caches hold, so it is main memory.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "bench/flat_world.h"

namespace {

using crawlerlab::bench::kSweepBytesPerCell;

// Four independent 64-bit accumulators: one dependent add chain would cap
// the baseline at one load per cycle and flatter every ratio against it.
uint64_t sumWords(const uint64_t* p, size_t words) {
    uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    size_t i = 0;
    for (; i + 4 <= words; i += 4) {
        s0 += p[i];
        s1 += p[i + 1];
        s2 += p[i + 2];
        s3 += p[i + 3];
    }
    for (; i < words; ++i) s0 += p[i];
    return s0 + s1 + s2 + s3;
}

void BM_ReadBaseline(benchmark::State& state) {
    const int64_t n = state.range(0);
    const size_t bytes = static_cast<size_t>(n * n) * kSweepBytesPerCell;
    // Rounded up to whole words; at 5x5 that is 632 bytes read for 625 charged.
    std::vector<uint64_t> buffer((bytes + 7) / 8, 1);
    for (auto _ : state) {
        benchmark::DoNotOptimize(buffer.data());
        const uint64_t sum = sumWords(buffer.data(), buffer.size());
        benchmark::DoNotOptimize(sum);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes));
}

BENCHMARK(BM_ReadBaseline)->Arg(5)->Arg(16)->Arg(64)->Arg(256)->Arg(1024);

}  // namespace

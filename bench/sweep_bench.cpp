// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// One optimal value-iteration sweep of core::sweep() (the plain deterministic
// fast path) and of core::sweepReference() (one backupState() per state) on
// flat worlds from 5x5 to 1024x1024. Every benchmark reports the bytes of
// kSweepBytesPerCell as bytes/s, so the ratio reporter can set it against
// the read baseline of the same size (read_baseline_bench.cpp).
#include <benchmark/benchmark.h>

#include <utility>
#include <vector>

#include "bench/flat_world.h"
#include "core/value_iteration.h"

namespace {

using crawlerlab::bench::FlatWorld;
using crawlerlab::bench::kSweepBytesPerCell;
namespace core = crawlerlab::core;

const core::SweepConfig kConfig = {0.95f, core::Backup::Optimal, nullptr};

enum class Path { Fast, Reference };

core::SweepStats runSweep(Path path, const core::GridWorld& w, const core::Value* from, core::Value* to) {
    return path == Path::Fast ? core::sweep(w, kConfig, from, to) : core::sweepReference(w, kConfig, from, to);
}

void sweepBenchmark(benchmark::State& state, Path path, bool inPlace) {
    const int n = static_cast<int>(state.range(0));
    const FlatWorld flat(n, n);
    std::vector<core::Value> a(flat.states(), 0.0f), b(flat.states(), 0.0f);
    core::Value* from = a.data();
    core::Value* to = inPlace ? a.data() : b.data();
    // A few sweeps first, so the timed ones see the nonzero, still changing
    // values of a real run rather than a field of zeros.
    for (int i = 0; i < 3; ++i) {
        runSweep(path, flat.world(), from, to);
        if (!inPlace) std::swap(from, to);
    }
    for (auto _ : state) {
        const core::SweepStats stats = runSweep(path, flat.world(), from, to);
        benchmark::DoNotOptimize(stats);
        benchmark::ClobberMemory();
        // Synchronous: the planner swaps the buffers after every sweep.
        if (!inPlace) std::swap(from, to);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * flat.states() *
                            static_cast<int64_t>(kSweepBytesPerCell));
    state.counters["cells/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * flat.states(), benchmark::Counter::kIsRate);
}

void BM_SweepSync(benchmark::State& state) { sweepBenchmark(state, Path::Fast, false); }
void BM_SweepInPlace(benchmark::State& state) { sweepBenchmark(state, Path::Fast, true); }
void BM_SweepReferenceSync(benchmark::State& state) { sweepBenchmark(state, Path::Reference, false); }
void BM_SweepReferenceInPlace(benchmark::State& state) { sweepBenchmark(state, Path::Reference, true); }

BENCHMARK(BM_SweepSync)->Arg(5)->Arg(16)->Arg(64)->Arg(256)->Arg(1024);
BENCHMARK(BM_SweepInPlace)->Arg(5)->Arg(16)->Arg(64)->Arg(256)->Arg(1024);
// The generic path is an order of magnitude slower; 1024 would only make the run long.
BENCHMARK(BM_SweepReferenceSync)->Arg(5)->Arg(16)->Arg(64)->Arg(256);
BENCHMARK(BM_SweepReferenceInPlace)->Arg(5)->Arg(16)->Arg(64)->Arg(256);

}  // namespace

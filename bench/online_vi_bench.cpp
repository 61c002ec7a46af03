// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Steps per second of the paper's Algorithm 1 (core::OnlineValueIteration,
// gamma 0.95, epsilon 0.1, in place) on the 5x5 flat world. One step is what
// the robot does once per arm move: act, let the environment move
// (core::intendedOutcome on the world), learn, which includes a full sweep.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/flat_world.h"
#include "core/online_value_iteration.h"

namespace {

using crawlerlab::bench::FlatWorld;
namespace core = crawlerlab::core;

void BM_OnlineValueIteration(benchmark::State& state) {
    const FlatWorld flat(5, 5);
    const core::GridWorld& w = flat.world();
    const core::StateId n = flat.states();
    // The agent knows the grid moves delta(s, a), not the rewards.
    std::vector<core::StateId> next(n * core::kActionCount);
    std::vector<core::Value> trueReward(n * core::kActionCount);
    core::buildDeterministicModel(w, next.data(), trueReward.data());
    std::vector<core::Value> rewards(n * core::kActionCount), values(n);
    std::vector<core::ActionMask> visited(n);
    core::OnlineValueIteration agent(n, next.data(), rewards.data(), values.data(), visited.data());
    core::OnlineValueIterationOptions options;
    options.gamma = 0.95f;
    options.epsilon.start = 0.1f;
    options.inPlace = true;
    agent.setOptions(options);
    core::Rng rng(42);
    core::StateId s = w.start;
    for (auto _ : state) {
        const int a = agent.act(s, rng);
        const core::Outcome o = core::intendedOutcome(w, s, a);
        agent.learn(s, a, o.reward);
        s = o.next;
    }
    benchmark::DoNotOptimize(values.data());
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

BENCHMARK(BM_OnlineValueIteration);

}  // namespace

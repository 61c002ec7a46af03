// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Steps per second of core::QLearning (alpha 0.5, gamma 0.9, epsilon 0.1) on
// the 5x5 flat world, with two environments: the grid world itself
// (core::intendedOutcome and core::availableActions, the generic transition
// rule) and a precomputed core::DeterministicModel (two table loads). The
// difference between the two is the cost of the environment step.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/flat_world.h"
#include "core/deterministic_model.h"
#include "core/q_learning.h"

namespace {

using crawlerlab::bench::FlatWorld;
namespace core = crawlerlab::core;

core::QLearningOptions qOptions() {
    core::QLearningOptions options;
    options.alpha = 0.5f;
    options.gamma = 0.9f;
    options.epsilon.start = 0.1f;
    return options;
}

void BM_QLearningGridEnv(benchmark::State& state) {
    const FlatWorld flat(5, 5);
    const core::GridWorld& w = flat.world();
    const core::StateId n = flat.states();
    std::vector<core::Value> q(n * core::kActionCount);
    std::vector<core::ActionMask> visited(n);
    core::QLearning agent(n, q.data(), visited.data());
    agent.setOptions(qOptions());
    core::Rng rng(42);
    core::StateId s = w.start;
    core::ActionMask available = core::availableActions(w, s);
    for (auto _ : state) {
        const int a = agent.act(s, available, rng);
        const core::Outcome o = core::intendedOutcome(w, s, a);
        // The next state's actions serve both the update and the next act().
        available = core::availableActions(w, o.next);
        agent.learn(s, a, o.reward, o.next, available, false, rng);
        s = o.next;
    }
    benchmark::DoNotOptimize(q.data());
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_QLearningModelEnv(benchmark::State& state) {
    const FlatWorld flat(5, 5);
    const core::GridWorld& w = flat.world();
    const core::StateId n = flat.states();
    std::vector<core::StateId> next(n * core::kActionCount);
    std::vector<core::Value> reward(n * core::kActionCount);
    core::buildDeterministicModel(w, next.data(), reward.data());
    const core::DeterministicModel model = {n, next.data(), reward.data()};
    // The actions of every state, computed once, as an environment would cache them.
    std::vector<core::ActionMask> actions(n);
    for (core::StateId i = 0; i < n; ++i) actions[i] = core::modelActions(model, i);
    std::vector<core::Value> q(n * core::kActionCount);
    std::vector<core::ActionMask> visited(n);
    core::QLearning agent(n, q.data(), visited.data());
    agent.setOptions(qOptions());
    core::Rng rng(42);
    core::StateId s = w.start;
    for (auto _ : state) {
        const int a = agent.act(s, actions[s], rng);
        const core::StateId to = model.next[s * core::kActionCount + a];
        agent.learn(s, a, model.reward[s * core::kActionCount + a], to, actions[to], false, rng);
        s = to;
    }
    benchmark::DoNotOptimize(q.data());
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

BENCHMARK(BM_QLearningGridEnv);
BENCHMARK(BM_QLearningModelEnv);

}  // namespace

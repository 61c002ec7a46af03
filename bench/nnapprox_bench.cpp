// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The neural V-function's trainers on the same data: the flat crawler world
// (bench/flat_world.h) of N x N cells, one-hot states, one hidden layer of 16
// tanh units, trained full batch towards the world's tabular v* (gamma 0.95)
// from the same seeded weights.
//  - BM_NnEpoch*/N: one epoch (forward, error, backpropagation of the gradient,
//    the trainer's step) per iteration: epochs per second. Backprop is the
//    baseline, so the ratio is RPROP's cost per epoch relative to plain
//    gradient descent's.
//  - BM_NnToGoal*/N/G: one iteration trains a fresh network until the error
//    falls under 1/G: goals per second, so the ratio is the speed-up in
//    wall-clock time to the goal; the counter `epochs` is the number of epochs
//    it took (the same every iteration: the seed is fixed).
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/flat_world.h"
#include "core/value_iteration.h"
#include "fitted_value_iteration.h"

namespace {

using namespace crawlerlab;
using crawlerlab::bench::FlatWorld;

const int kEpochLimit = 100000;

std::vector<core::Value> optimalValues(const core::GridWorld& world) {
    core::PlannerOptions options;
    options.gamma = 0.95f;
    options.theta = 1e-6f;
    std::vector<core::Value> first(core::stateCount(world), 0), second(first.size(), 0);
    core::ValueIterationPlanner planner(world, options, first.data(), second.data(), nullptr);  // γ < 1
    while (planner.step() == core::StopReason::None) {
    }
    return std::vector<core::Value>(planner.values(), planner.values() + first.size());
}

void start(FittedValueIteration& fit, const core::GridWorld& world, const std::vector<core::Value>& targets,
           TrainerKind kind) {
    NetworkOptions network;
    network.hidden = {16};
    TrainerOptions trainer;
    trainer.kind = kind;
    fit.reset(world, network, trainer, 1);
    fit.setTargets(targets.data());
}

void epochs(benchmark::State& state, TrainerKind kind) {
    const FlatWorld flat(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)));
    const std::vector<core::Value> targets = optimalValues(flat.world());
    FittedValueIteration fit;
    start(fit, flat.world(), targets, kind);
    double error = 0;
    for (auto _ : state) {
        error = fit.trainEpoch();
        benchmark::DoNotOptimize(error);
    }
    state.counters["final_mse"] = error;
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void toGoal(benchmark::State& state, TrainerKind kind) {
    const FlatWorld flat(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)));
    const std::vector<core::Value> targets = optimalValues(flat.world());
    const double goal = 1.0 / static_cast<double>(state.range(1));
    FittedValueIteration fit;
    int used = 0;
    for (auto _ : state) {
        start(fit, flat.world(), targets, kind);
        used = kEpochLimit + 1;
        for (int epoch = 1; epoch <= kEpochLimit; ++epoch)
            if (fit.trainEpoch() < goal) {
                used = epoch;
                break;
            }
    }
    if (used > kEpochLimit) state.SkipWithError("the error never fell under the goal");
    state.counters["epochs"] = used;
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_NnEpochBackpropBaseline(benchmark::State& state) { epochs(state, TrainerKind::Backprop); }
void BM_NnEpochIRpropMinus(benchmark::State& state) { epochs(state, TrainerKind::IRpropMinus); }
void BM_NnEpochIRpropPlus(benchmark::State& state) { epochs(state, TrainerKind::IRpropPlus); }
void BM_NnToGoalBackpropBaseline(benchmark::State& state) { toGoal(state, TrainerKind::Backprop); }
void BM_NnToGoalIRpropMinus(benchmark::State& state) { toGoal(state, TrainerKind::IRpropMinus); }
void BM_NnToGoalIRpropPlus(benchmark::State& state) { toGoal(state, TrainerKind::IRpropPlus); }

BENCHMARK(BM_NnEpochBackpropBaseline)->Arg(5)->Arg(10);
BENCHMARK(BM_NnEpochIRpropMinus)->Arg(5)->Arg(10);
BENCHMARK(BM_NnEpochIRpropPlus)->Arg(5)->Arg(10);
BENCHMARK(BM_NnToGoalBackpropBaseline)->Args({5, 1000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NnToGoalIRpropMinus)->Args({5, 1000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NnToGoalIRpropPlus)->Args({5, 1000})->Unit(benchmark::kMillisecond);

}  // namespace

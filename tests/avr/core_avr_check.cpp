// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Links the core algorithms the robot runs (planning, Algorithm 1,
// Q-learning, exploration) into one ATmega32 program so that avr-size reports
// what the robot would carry. Volatile sinks keep the optimiser from
// discarding the work. The crawler kinematics are compiled for the AVR too
// (cmake/AvrCheck.cmake compiles every core source) but not linked here: the
// virtual robot runs them on the host, and with them the program would nearly
// fill the 32 KB of flash.
#include "core/online_value_iteration.h"
#include "core/policy_cycle.h"
#include "core/q_learning.h"
#include "core/value_iteration.h"

using namespace crawlerlab::core;

namespace {
const int kRows = 5, kCols = 5, kStates = kRows * kCols;
CellKind cells[kStates];
Value rewards[kStates * kActionCount];
Value valuesA[kStates], valuesB[kStates];
uint8_t marks[kStates];
StateId next[kStates * kActionCount];
// One table serves as the model's rewards, the learned rewards and Q in turn:
// 32-bit StateIds and floats make 5x5 tables 400 bytes each on a 2 KB part.
Value table[kStates * kActionCount];
ActionMask visited[kStates], policy[kStates];
volatile Value sink;
volatile int32_t sinkInt;
}  // namespace

int main() {
    GridWorld world = {kRows, kCols, cells, rewards, nullptr, nullptr, 0, nullptr, 0, EdgeRule::Block, 0};
    for (int c = 1; c < kCols; ++c) rewards[(2 * kCols + c) * kActionCount + Left] = 1;
    if (validateWorld(world) != WorldError::None) return 1;

    PlannerOptions options;
    ValueIterationPlanner planner(world, options, valuesA, valuesB, marks);
    planner.run();
    greedyPolicy(world, planner.values(), options.gamma, policy);

    buildDeterministicModel(world, next, table);
    DeterministicModel model = {kStates, next, table};
    PolicyCycle cycle = findPolicyCycle(model, policy, world.start);
    sink = cycle.averageReward;

    Rng rng(42);
    OnlineValueIteration agent(kStates, next, table, valuesA, visited);
    StateId s = world.start;
    for (int t = 0; t < 100; ++t) {
        const int a = agent.act(s, rng);
        const Outcome o = intendedOutcome(world, s, a);
        agent.learn(s, a, o.reward);
        s = o.next;
    }
    QLearning learner(kStates, table, visited);
    const int a = learner.act(s, availableActions(world, s), rng);
    sink = learner.learn(s, a, 1, s, availableActions(world, s), false, rng);
    sinkInt = s;
    return 0;
}

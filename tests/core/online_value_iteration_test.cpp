// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/online_value_iteration.h"
#include "core/policy_cycle.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeFlat;
using crawlerlab::testing::makeWorld;

namespace {
struct Learner {
    std::vector<StateId> next;
    std::vector<Value> truthReward, rewards, values;
    std::vector<ActionMask> visited, policy;
    DeterministicModel truth;
    OnlineValueIteration agent;

    explicit Learner(const GridWorld& w)
        : next(stateCount(w) * kActionCount),
          truthReward(next.size()),
          rewards(next.size()),
          values(stateCount(w)),
          visited(stateCount(w)),
          policy(stateCount(w)),
          agent(stateCount(w), next.data(), rewards.data(), values.data(), visited.data()) {
        buildDeterministicModel(w, next.data(), truthReward.data());
        truth = {stateCount(w), next.data(), truthReward.data()};
    }
};

// Steps until the greedy cycle from the start first pays `target` on average; -1 if never within `limit`.
int stepsToGait(uint32_t seed, Value gamma, Value epsilon, Value target, int limit) {
    auto w = makeFlat();
    Learner l(w.world);
    OnlineValueIterationOptions o;
    o.gamma = gamma;
    o.epsilon.start = epsilon;
    l.agent.setOptions(o);
    Rng rng(seed);
    StateId s = w.world.start;
    for (int t = 1; t <= limit; ++t) {
        const int a = l.agent.act(s, rng);
        const Outcome out = intendedOutcome(w.world, s, a);
        l.agent.learn(s, a, out.reward);
        s = out.next;
        const PolicyCycle c = greedyCycleIn(l.agent.model(), l.agent.values(), gamma, l.truth, w.world.start,
                                            l.policy.data());
        if (c.found && c.averageReward >= target - 1e-6f) return t;
    }
    return -1;
}
}  // namespace

TEST(OnlineValueIteration, StoresTheObservedRewardAndSweepsAfterEveryAction) {
    auto w = makeWorld({"S.."});
    Learner l(w.world);
    OnlineValueIterationOptions o;
    o.gamma = 0.5f;
    l.agent.setOptions(o);
    l.agent.learn(1, Right, 4);
    // One in-place sweep in state order: V(0) = max(0 + .5*V(1)) = 0 (V(1) still 0),
    // V(1) = max(r(1,left) + .5*V(0), r(1,right) + .5*V(2)) = 4, V(2) = 0 + .5*4 = 2.
    EXPECT_FLOAT_EQ(l.rewards[1 * kActionCount + Right], 4);
    EXPECT_EQ(l.visited[1], actionBit(Right));
    EXPECT_FLOAT_EQ(l.values[0], 0);
    EXPECT_FLOAT_EQ(l.values[1], 4);
    EXPECT_FLOAT_EQ(l.values[2], 2);
    EXPECT_EQ(l.agent.greedy(0), actionBit(Right));
}

TEST(OnlineValueIteration, GreedyChoiceFollowsRewardPlusDiscountedValue) {
    auto w = makeWorld({"S..", "..."});
    Learner l(w.world);
    OnlineValueIterationOptions o;
    o.epsilon.start = 0;
    l.agent.setOptions(o);
    l.agent.learn(0, Down, 1);
    Rng rng(3);
    for (int i = 0; i < 20; ++i) EXPECT_EQ(l.agent.act(0, rng), Down);
}

TEST(OnlineValueIteration, SameSeedGivesTheSameRun) {
    EXPECT_EQ(stepsToGait(11, 0.95f, 0.1f, 0.4f, 3000), stepsToGait(11, 0.95f, 0.1f, 0.4f, 3000));
}

TEST(OnlineValueIteration, LearnsTheOptimalFlatGaitOnEverySeed) {
    // Paper settings for the flat surface (gamma 0.95 so that the 0.4 gait is optimal, epsilon 0.1).
    std::vector<int> steps;
    for (uint32_t seed = 1; seed <= 100; ++seed) steps.push_back(stepsToGait(seed, 0.95f, 0.1f, 0.4f, 20000));
    const int failures = static_cast<int>(std::count(steps.begin(), steps.end(), -1));
    std::sort(steps.begin(), steps.end());
    const int median = (steps[49] + steps[50]) / 2;
    std::printf("online value iteration on flat, gamma 0.95, epsilon 0.1: median %d steps to the 0.4 gait "
                "over 100 seeds, 90th percentile %d, max %d\n",
                median, steps[89], steps[99]);
    RecordProperty("median_steps_to_optimal_gait", median);
    EXPECT_EQ(failures, 0);
    EXPECT_LT(median, 2000);
}

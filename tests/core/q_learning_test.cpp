// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/q_learning.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeCliff;
using crawlerlab::testing::makeWorld;

namespace {
// Mean online return per episode over `episodes` episodes of cliff walking.
double cliffOnlineReturn(bool sarsa, uint32_t seed, int episodes) {
    auto w = makeCliff();
    std::vector<Value> q(w.cells.size() * kActionCount);
    std::vector<ActionMask> visited(w.cells.size());
    QLearning learner(stateCount(w.world), q.data(), visited.data());
    QLearningOptions o;
    o.alpha = 0.5f;
    o.gamma = 1;
    o.epsilon.start = 0.1f;
    o.sarsa = sarsa;
    learner.setOptions(o);
    learner.reset();
    Rng rng(seed);
    double total = 0;
    for (int e = 0; e < episodes; ++e) {
        StateId s = w.world.start;
        for (int t = 0; t < 10000 && !isTerminal(w.world, s); ++t) {
            const int a = learner.act(s, availableActions(w.world, s), rng);
            const Outcome out = intendedOutcome(w.world, s, a);
            const bool terminal = isTerminal(w.world, out.next);
            learner.learn(s, a, out.reward, out.next, availableActions(w.world, out.next), terminal, rng);
            total += out.reward;
            s = out.next;
        }
        learner.endEpisode();
    }
    return total / episodes;
}
}  // namespace

TEST(QLearning, UpdateMatchesTheWatkinsFormula) {
    auto w = makeWorld({"S.."});
    std::vector<Value> q(12, 0);
    std::vector<ActionMask> visited(3);
    QLearning l(3, q.data(), visited.data());
    QLearningOptions o;
    o.alpha = 0.5f;
    o.gamma = 0.9f;
    l.setOptions(o);
    q[1 * kActionCount + Right] = 2;
    q[1 * kActionCount + Left] = 4;
    Rng rng(1);
    // Q(0,right) += 0.5 (1 + 0.9 * max(4, 2) - 0) = 2.3
    const Value error = l.learn(0, Right, 1, 1, actionBit(Left) | actionBit(Right), false, rng);
    EXPECT_FLOAT_EQ(error, 4.6f);
    EXPECT_FLOAT_EQ(q[0 * kActionCount + Right], 2.3f);
    // A terminal successor contributes nothing: Q(1,right) += 0.5 (10 - 2) = 6.
    l.learn(1, Right, 10, 2, 0, true, rng);
    EXPECT_FLOAT_EQ(q[1 * kActionCount + Right], 6);
}

TEST(QLearning, SarsaUsesTheNextActionItWillTake) {
    auto w = makeWorld({"S.."});
    std::vector<Value> q(12, 0);
    std::vector<ActionMask> visited(3);
    QLearning l(3, q.data(), visited.data());
    QLearningOptions o;
    o.alpha = 1;
    o.gamma = 1;
    o.epsilon.start = 1;  // always explore, so the next action is random
    o.sarsa = true;
    l.setOptions(o);
    q[1 * kActionCount + Left] = 5;
    q[1 * kActionCount + Right] = -5;
    Rng rng(7);
    for (int i = 0; i < 20; ++i) {
        q[0 * kActionCount + Right] = 0;
        l.learn(0, Right, 0, 1, actionBit(Left) | actionBit(Right), false, rng);
        const int taken = l.act(1, actionBit(Left) | actionBit(Right), rng);
        EXPECT_FLOAT_EQ(q[0 * kActionCount + Right], q[1 * kActionCount + taken]) << "target uses the action taken";
    }
}

TEST(QLearning, OptimisticInitialValuesFillTheTable) {
    std::vector<Value> q(8, 0);
    std::vector<ActionMask> visited(2);
    QLearning l(2, q.data(), visited.data());
    QLearningOptions o;
    o.initialValue = 3;
    l.setOptions(o);
    l.reset();
    for (Value v : q) EXPECT_EQ(v, 3);
}

TEST(QLearning, SarsaEarnsMoreOnlineThanQLearningOnTheCliff) {
    // Sutton & Barto, Example 6.6: with epsilon 0.1, SARSA learns the safe path and
    // its online return beats Q-learning's, which walks the edge and falls.
    std::vector<double> sarsa, qlearning;
    for (uint32_t seed = 1; seed <= 10; ++seed) {
        sarsa.push_back(cliffOnlineReturn(true, seed, 500));
        qlearning.push_back(cliffOnlineReturn(false, seed, 500));
    }
    std::sort(sarsa.begin(), sarsa.end());
    std::sort(qlearning.begin(), qlearning.end());
    const double sarsaMedian = (sarsa[4] + sarsa[5]) / 2, qMedian = (qlearning[4] + qlearning[5]) / 2;
    std::printf("cliff walking, median online return per episode over 10 seeds: SARSA %.1f, Q-learning %.1f\n",
                sarsaMedian, qMedian);
    EXPECT_GT(sarsaMedian, qMedian + 10);
    // Sutton & Barto's Figure 6.4 shows about -25 and -50.
    EXPECT_GT(sarsaMedian, -40);
    EXPECT_LT(qMedian, -35);
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// core/compact_learning.h against independent references: exact integer
// products for mulQ15, and core's float Algorithm 1 (OnlineValueIteration)
// and a float Q-learning update for the fixed-point learners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/compact_learning.h"
#include "core/online_value_iteration.h"

using namespace crawlerlab::core;

TEST(CompactLearning, MulQ15IsTheExactFlooredProduct) {
    Rng rng(7);
    for (int i = 0; i < 100000; ++i) {
        const int32_t v = static_cast<int32_t>(rng.next());
        const uint16_t q = static_cast<uint16_t>(rng.below(0x8001));
        const int64_t exact = static_cast<int64_t>(v) * q;
        const int64_t floored = exact >= 0 ? exact / 32768 : -((-exact + 32767) / 32768);
        ASSERT_EQ(mulQ15(v, q), floored) << v << " * " << q;
    }
    EXPECT_EQ(mulQ15(kInt32Min, 0x8000), kInt32Min);
}

TEST(CompactLearning, AddSaturatedClampsAtTheInt32Range) {
    EXPECT_EQ(addSaturated(kInt32Max, 1), kInt32Max);
    EXPECT_EQ(addSaturated(kInt32Min, -1), kInt32Min);
    EXPECT_EQ(addSaturated(-5, 3), -2);
}

TEST(CompactLearning, NeighboursAreBlockedAtTheJointLimits) {
    const CompactGrid grid = {3, 4};
    EXPECT_EQ(compactNext(grid, 0, Up), kCompactNoState);
    EXPECT_EQ(compactNext(grid, 0, Left), kCompactNoState);
    EXPECT_EQ(compactNext(grid, 0, Down), 4);
    EXPECT_EQ(compactNext(grid, 0, Right), 1);
    EXPECT_EQ(compactNext(grid, 11, Down), kCompactNoState);
    EXPECT_EQ(compactNext(grid, 11, Right), kCompactNoState);
    EXPECT_EQ(compactAvailable(grid, 5), 0x0F);
}

TEST(CompactLearning, SweepsMatchCoresFloatAlgorithmOne) {
    // The same rewards learned in the same order: V of the fixed-point sweep stays within a few Q16.16 steps
    // per sweep of the float agent's V (floor rounding loses at most 1/65536 per multiply).
    for (int size : {5, 10}) {
        const CompactGrid grid = {static_cast<uint8_t>(size), static_cast<uint8_t>(size)};
        const int states = grid.states();
        std::vector<StateId> next(states * 4);
        for (int s = 0; s < states; ++s)
            for (int a = 0; a < 4; ++a) next[s * 4 + a] = compactNext(grid, s, a);
        std::vector<Value> rewards(states * 4), values(states);
        std::vector<ActionMask> visited(states);
        OnlineValueIteration reference(states, next.data(), rewards.data(), values.data(), visited.data());
        OnlineValueIterationOptions options;
        options.gamma = 0.9f;
        reference.setOptions(options);
        std::vector<int16_t> r(states * 4);
        std::vector<int32_t> v(states);
        CompactValueIteration compact(grid, r.data(), v.data());
        compact.reset();
        const uint16_t gamma = 29491;  // 0.9 in Q1.15 (0.899994)
        options.gamma = gamma / 32768.0f;
        reference.setOptions(options);
        Rng rng(3);
        double worst = 0;
        for (int step = 0; step < 400; ++step) {
            const uint16_t s = static_cast<uint16_t>(rng.below(states));
            const int a = rng.pickAction(compactAvailable(grid, s));
            const int16_t reward = static_cast<int16_t>(static_cast<int>(rng.below(41)) - 20);
            reference.learn(s, a, reward);
            compact.learn(s, a, reward, gamma);
            for (int i = 0; i < states; ++i)
                worst = std::fmax(worst, std::fabs(v[i] / 65536.0 - values[i]) / (1 + std::fabs(values[i])));
        }
        EXPECT_LT(worst, 1e-3) << size << "x" << size;
        for (int s = 0; s < states; ++s) {
            int32_t q[4];
            const ActionMask available = compact.actionValues(s, gamma, q);
            int best = -1;
            for (int a = 0; a < 4; ++a)
                if (hasAction(available, a) && (best < 0 || q[a] > q[best])) best = a;
            const double margin = 0.01;  // only compare where the float agent's choice is not a near tie
            const ActionMask greedy = reference.greedy(s);
            bool nearTie = false;
            for (int a = 0; a < 4; ++a)
                if (hasAction(available, a) && a != best && std::fabs(q[a] - q[best]) / 65536.0 < margin) nearTie = true;
            if (!nearTie) {
                EXPECT_TRUE(hasAction(greedy, best)) << "state " << s;
            }
        }
    }
}

TEST(CompactLearning, GammaValueTableSweepsExactlyAsTheRollingRows) {
    // The firmware's 5x5 build keeps gamma V in a table between sweeps: bit for bit the same V and residuals as
    // the rolling rows, across gamma changes, resets and V written from outside (which invalidate the table).
    for (const CompactGrid grid : {CompactGrid{1, 1}, CompactGrid{1, 4}, CompactGrid{4, 1}, CompactGrid{2, 2},
                                   CompactGrid{5, 5}, CompactGrid{5, 6}, CompactGrid{7, 3}, CompactGrid{10, 10}}) {
        const int states = grid.states();
        std::vector<int16_t> r(states * 4);
        std::vector<int32_t> rolling(states), cached(states), gammaValues(states);
        CompactValueIteration a(grid, r.data(), rolling.data());
        CompactValueIteration b(grid, r.data(), cached.data());
        b.useGammaValues(gammaValues.data());
        a.reset();
        b.reset();
        Rng rng(17);
        uint16_t gamma = 29491;
        for (int step = 0; step < 600; ++step) {
            const uint16_t s = static_cast<uint16_t>(rng.below(states));
            const ActionMask available = compactAvailable(grid, s);
            if (available != 0) r[s * 4 + rng.pickAction(available)] = static_cast<int16_t>(int(rng.below(61)) - 30);
            if (step % 97 == 0) gamma = static_cast<uint16_t>(rng.below(0x8000));
            if (step % 131 == 0) {
                const int32_t written = static_cast<int32_t>(rng.next() >> 4) - (1 << 27);
                rolling[s] = written;
                cached[s] = written;
                b.invalidateGammaValues();
            }
            if (step == 300) {
                a.reset();
                b.reset();
            }
            const std::string where = std::to_string(grid.rows) + "x" + std::to_string(grid.cols) + " step " +
                                      std::to_string(step);
            ASSERT_EQ(a.sweepRollingRows(gamma), b.sweep(gamma)) << where;
            ASSERT_EQ(rolling, cached) << where;
        }
    }
}

TEST(CompactLearning, QLearningUpdateMatchesTheFloatFormula) {
    const CompactGrid grid = {5, 5};
    std::vector<int16_t> table(100);
    CompactQLearning learner(grid, table.data());
    learner.reset();
    std::vector<double> reference(100, 0.0);
    const uint16_t alpha = 16384, gamma = 29491;
    Rng rng(11);
    for (int step = 0; step < 2000; ++step) {
        const uint16_t s = static_cast<uint16_t>(rng.below(25));
        const int a = rng.pickAction(compactAvailable(grid, s));
        const uint16_t n = static_cast<uint16_t>(compactNext(grid, s, a));
        const int16_t reward = static_cast<int16_t>(static_cast<int>(rng.below(21)) - 5);
        double best = -1e9;
        for (int b = 0; b < 4; ++b)
            if (hasAction(compactAvailable(grid, n), b)) best = std::fmax(best, reference[n * 4 + b]);
        reference[s * 4 + a] += alpha / 32768.0 * (reward + gamma / 32768.0 * best - reference[s * 4 + a]);
        learner.learn(s, a, reward, n, alpha, gamma);
    }
    // Each update floors twice (gamma max Q and alpha times the error): at most 2/64 low per update, which the
    // discount carries on at most 1 / (1 - gamma) times.
    const double bound = 2.0 / 64 / (1 - gamma / 32768.0);
    for (int i = 0; i < 100; ++i) EXPECT_NEAR(table[i] / 64.0, reference[i], bound) << i;
}

TEST(CompactLearning, EpsilonOneIsUniformAndZeroIsGreedy) {
    Rng rng(5);
    const int32_t q[4] = {0, 10, 5, 10};
    int counts[4] = {};
    for (int i = 0; i < 4000; ++i) ++counts[compactEpsilonGreedy(q, 0x0F, 0, rng)];
    EXPECT_EQ(counts[0] + counts[2], 0);
    EXPECT_GT(counts[1], 1800);
    EXPECT_GT(counts[3], 1800);
    int uniform[4] = {};
    for (int i = 0; i < 4000; ++i) ++uniform[compactEpsilonGreedy(q, 0x0F, 0x8000, rng)];
    for (int a = 0; a < 4; ++a) EXPECT_GT(uniform[a], 850);
}

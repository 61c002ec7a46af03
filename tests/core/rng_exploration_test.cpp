// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <cmath>

#include "core/exploration.h"

using namespace crawlerlab::core;

TEST(Rng, UniformStaysInTheUnitIntervalWithTheRightMean) {
    Rng rng(5);
    double sum = 0;
    for (int i = 0; i < 100000; ++i) {
        const Value u = rng.uniform();
        ASSERT_GE(u, 0);
        ASSERT_LT(u, 1);
        sum += u;
    }
    EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Rng, BelowIsUniformOverItsRange) {
    Rng rng(9);
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < 30000; ++i) ++counts[rng.below(3)];
    for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // about 4 standard deviations
}

TEST(Rng, DifferentSeedsGiveDifferentStreams) {
    Rng a(1), b(2);
    int same = 0;
    for (int i = 0; i < 100; ++i) same += a.next() == b.next();
    EXPECT_LT(same, 2);
}

TEST(Rng, PickActionOnlyPicksSetBits) {
    Rng rng(3);
    int counts[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4000; ++i) ++counts[rng.pickAction(actionBit(Down) | actionBit(Right))];
    EXPECT_EQ(counts[Up] + counts[Left], 0);
    EXPECT_NEAR(counts[Down], 2000, 200);
    EXPECT_EQ(rng.pickAction(0), -1);
}

TEST(Exploration, EpsilonSchedulesDecayAsDocumented) {
    EpsilonSchedule e;
    e.start = 0.5f;
    EXPECT_FLOAT_EQ(e.at(1000), 0.5f);
    e.kind = DecayKind::Exponential;
    e.rate = 0.9f;
    e.end = 0.1f;
    EXPECT_NEAR(e.at(2), 0.5 * 0.81, 1e-6);
    EXPECT_FLOAT_EQ(e.at(100), 0.1f) << "floored at end";
    e.kind = DecayKind::Linear;
    e.steps = 10;
    EXPECT_FLOAT_EQ(e.at(5), 0.3f);
    EXPECT_FLOAT_EQ(e.at(10), 0.1f);
}

TEST(Exploration, EpsilonGreedyExploresAtTheGivenRate) {
    const Value q[4] = {0, 5, 0, 0};
    Rng rng(4);
    int greedy = 0;
    for (int i = 0; i < 20000; ++i) greedy += epsilonGreedyAction(q, 0xF, 0.2f, rng) == Down;
    // P(down) = 0.8 + 0.2 / 4 = 0.85.
    EXPECT_NEAR(greedy / 20000.0, 0.85, 0.01);
}

TEST(Exploration, GreedyBreaksTiesUniformly) {
    const Value q[4] = {1, 1, 0, 1};
    Rng rng(8);
    int counts[4] = {0, 0, 0, 0};
    for (int i = 0; i < 9000; ++i) ++counts[greedyAction(q, 0xF, rng)];
    EXPECT_EQ(counts[Left], 0);
    for (int a : {Up, Down, Right}) EXPECT_NEAR(counts[a], 3000, 250);
}

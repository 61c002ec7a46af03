// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// core/compact_exploration.h, the robot's fixed-point exploration, against independent references: the bonus
// table against sqrt, the running mean against the mean of the counts computed in double, the choice against the
// float counter rule of core/exploration.h, and its scale-freeness (counts times k give the same actions).
#include "core/compact_exploration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "core/exploration.h"

using namespace crawlerlab::core;

namespace {

const CompactGrid kGrid = {5, 5};

struct RobotExplorer {
    std::vector<uint8_t> memory = std::vector<uint8_t>(25 * 4, 0xAA);
    CompactExplorer explorer{kGrid, memory.data()};
    RobotExplorer() { explorer.reset(); }
};

}  // namespace

TEST(CompactExploration, TheBonusTableIsOneOverTheRootOfOnePlusTheVisits) {
    for (int n = 0; n <= kCompactMaxVisits; ++n)
        EXPECT_EQ(compactBonusFactor(static_cast<uint8_t>(n)), std::lround(32768 / std::sqrt(1.0 + n))) << n;
    EXPECT_EQ(compactBonusFactor(200), compactBonusFactor(kCompactMaxVisits)) << "visits saturate";
}

TEST(CompactExploration, ResetForgetsVisitsAndTheRangeHasThePlaceholderUnit) {
    RobotExplorer e;
    for (int i = 0; i < 100; ++i) EXPECT_EQ(e.explorer.visits(static_cast<uint16_t>(i / 4), i % 4), 0) << i;
    EXPECT_TRUE(e.explorer.rangeEmpty());
    EXPECT_EQ(e.explorer.unit(), kCompactPlaceholderUnit);
    EXPECT_EQ(e.explorer.optimism(), 2) << "0.1 x 16 = 1.6, rounded";
    EXPECT_EQ(e.explorer.lastAction(), -1);
}

TEST(CompactExploration, TheStoredRewardIsTheRunningMeanOfTheCounts) {
    // Noisy counts around 7: after each one r(s,a) is the mean of the counts so far (in double), to within the
    // half count of rounding plus the sixteenths the nibble keeps, for the 15 visits the mean is exact over.
    RobotExplorer e;
    const int counts[15] = {7, 9, 5, 8, 6, 7, 10, 4, 7, 8, 6, 7, 9, 5, 7};
    int16_t stored = 0;
    double sum = 0;
    for (int i = 0; i < 15; ++i) {
        const CompactExplorer::Observation o = e.explorer.observe(3, Right, static_cast<int16_t>(counts[i]), stored);
        stored = o.reward;
        sum += counts[i];
        EXPECT_NEAR(stored, sum / (i + 1), 0.5 + 1.0 / 16 * (i + 1)) << "after " << i + 1 << " counts";
        if (i == 0) {
            EXPECT_EQ(stored, 7) << "the first visit stores the count itself";
        }
    }
    EXPECT_EQ(e.explorer.visits(3, Right), kCompactMaxVisits);
    EXPECT_EQ(stored, 7);
    // By hand: 10, then 12 (mean 11), then 14 (mean 12), exactly.
    RobotExplorer h;
    EXPECT_EQ(h.explorer.observe(0, Down, 10, 0).reward, 10);
    EXPECT_EQ(h.explorer.observe(0, Down, 12, 10).reward, 11);
    EXPECT_EQ(h.explorer.observe(0, Down, 14, 11).reward, 12);
    // Negative counts: the mean of -3 and -4 is -3.5, rounded half up to -3 (as 3.5 rounds to 4).
    RobotExplorer n;
    EXPECT_EQ(n.explorer.observe(1, Up, -3, 0).reward, -3);
    EXPECT_EQ(n.explorer.observe(1, Up, -4, -3).reward, -3);
}

TEST(CompactExploration, ExtremeCountsSaturateInsteadOfWrapping) {
    RobotExplorer e;
    int16_t stored = e.explorer.observe(0, Right, 32767, 0).reward;
    EXPECT_EQ(stored, 32767);
    stored = e.explorer.observe(0, Right, 32767, stored).reward;
    EXPECT_EQ(stored, 32767);
    stored = e.explorer.observe(0, Right, -32768, stored).reward;
    EXPECT_EQ(stored, 10922) << "(2 x 32767 - 32768) / 3, without overflowing the 1/16-count mean";
}

TEST(CompactExploration, TheRangeWidensWithEveryNewExtremeAndReportsTheFirstRealUnit) {
    RobotExplorer e;
    CompactExplorer::Observation o = e.explorer.observe(0, Right, 0, 0);
    EXPECT_FALSE(o.unitChanged) << "a zero count keeps the placeholder";
    o = e.explorer.observe(1, Right, 40, 0);
    EXPECT_TRUE(o.unitChanged);
    EXPECT_TRUE(o.wasEmpty);
    EXPECT_EQ(e.explorer.unit(), 40);
    EXPECT_EQ(e.explorer.optimism(), 4);
    o = e.explorer.observe(2, Left, -10, 0);
    EXPECT_TRUE(o.unitChanged);
    EXPECT_FALSE(o.wasEmpty);
    EXPECT_EQ(e.explorer.unit(), 50);
    o = e.explorer.observe(2, Left, 20, -10);
    EXPECT_FALSE(o.unitChanged);
}

TEST(CompactExploration, TheCounterRuleChoosesAsTheFloatRuleInUnitsOfTheRange) {
    // Random action values and visits: the fixed-point choice equals core's float counterAction() with bonus
    // 2 u, except where two scores are closer than the fixed point's rounding (skipped, counted).
    Rng values(11);
    int compared = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        RobotExplorer e;
        const int16_t big = static_cast<int16_t>(1 + values.below(200));
        e.explorer.observe(24, Up, big, 0);  // the unit: 0..big
        const uint16_t s = static_cast<uint16_t>(values.below(24));
        uint16_t counts[4];
        for (int a = 0; a < 4; ++a) {
            counts[a] = static_cast<uint16_t>(values.below(6));
            int16_t stored = 0;
            for (int k = 0; k < counts[a]; ++k) stored = e.explorer.observe(s, a, 1, stored).reward;
        }
        int32_t q[4];
        Value qf[4];
        for (int a = 0; a < 4; ++a) {
            q[a] = static_cast<int32_t>(values.below(1u << 24)) - (1 << 23);
            qf[a] = static_cast<Value>(q[a] / 65536.0);
        }
        Value score[4];
        for (int a = 0; a < 4; ++a) score[a] = qf[a] + 2.0f * big / std::sqrt(1.0f + counts[a]);
        bool close = false;
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) close = close || std::fabs(score[a] - score[b]) < 0.01f;
        if (close) continue;
        ++compared;
        Rng r1(1), r2(1);
        const int fixed = e.explorer.choose(CompactRule::Counter, q, 0xF, s, 0, r1);
        EXPECT_EQ(fixed, counterAction(qf, 0xF, counts, 2.0f * big, r2)) << "trial " << trial;
    }
    EXPECT_GT(compared, 1900);
}

TEST(CompactExploration, CountsTimesKGiveTheSameActions) {
    // The rule's scale-freeness in whole counts: the same walk with every count times 3 (and the action
    // values with it) chooses the same actions, seed for seed. Each pair pays the same count every time, so
    // its mean is exactly that count at both scales.
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        RobotExplorer one, three;
        Rng r1(seed), r3(seed);
        uint16_t s = 12;
        int16_t stored1[100] = {}, stored3[100] = {};
        for (int step = 0; step < 60; ++step) {
            const ActionMask available = compactAvailable(kGrid, s);
            int32_t q1[4], q3[4];
            for (int a = 0; a < 4; ++a) {
                q1[a] = static_cast<int32_t>(stored1[s * 4 + a]) * 65536;
                q3[a] = static_cast<int32_t>(stored3[s * 4 + a]) * 65536;
            }
            const int a1 = one.explorer.choose(CompactRule::Counter, q1, available, s, 0, r1);
            const int a3 = three.explorer.choose(CompactRule::Counter, q3, available, s, 0, r3);
            ASSERT_EQ(a1, a3) << "seed " << seed << " step " << step;
            const int16_t count = static_cast<int16_t>((s * 4 + a1) * 7 % 9 - 4);
            stored1[s * 4 + a1] = one.explorer.observe(s, a1, count, stored1[s * 4 + a1]).reward;
            stored3[s * 4 + a1] =
                three.explorer.observe(s, a1, static_cast<int16_t>(3 * count), stored3[s * 4 + a1]).reward;
            s = compactNext(kGrid, s, a1);
        }
    }
}

TEST(CompactExploration, RepeatLastKeepsAStrokeAmongTiesAndOtherwiseDraws) {
    RobotExplorer e;
    const int32_t q[4] = {0, 0, 0, 0};
    e.explorer.observe(7, Left, 0, 0);  // the last action: left, in a state other than the one asked about
    Rng rng(3);
    for (int i = 0; i < 20; ++i) EXPECT_EQ(e.explorer.choose(CompactRule::Counter, q, 0xF, 12, 0, rng), Left);
    // Left tried once in state 12 is no longer among the best: the others are drawn at random.
    e.explorer.observe(12, Left, 0, 0);
    std::set<int> seen;
    for (int i = 0; i < 200; ++i) seen.insert(e.explorer.choose(CompactRule::Counter, q, 0xF, 12, 0, rng));
    EXPECT_EQ(seen, (std::set<int>{Up, Down, Right}));
    EXPECT_EQ(e.explorer.choose(CompactRule::Counter, q, 0, 12, 0, rng), -1) << "nothing available";
}

TEST(CompactExploration, EpsilonGreedyIsThePapersRule) {
    RobotExplorer e;
    const int32_t q[4] = {0, 10, 5, 10};
    Rng a(9), b(9);
    for (int i = 0; i < 500; ++i)
        EXPECT_EQ(e.explorer.choose(CompactRule::EpsilonGreedy, q, 0xF, 0, 3277, a),
                  compactEpsilonGreedy(q, 0xF, 3277, b));
}

TEST(CompactExploration, MarkAllVisitedTakesTheRangeFromTheWrittenRewards) {
    RobotExplorer e;
    std::vector<int16_t> rewards(100, 0);
    rewards[5] = -6;
    rewards[50] = 30;
    e.explorer.markAllVisited(rewards.data());
    EXPECT_EQ(e.explorer.unit(), 36);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(e.explorer.visits(static_cast<uint16_t>(i / 4), i % 4), 1);
    RobotExplorer q;
    q.explorer.markAllVisited(nullptr);
    EXPECT_TRUE(q.explorer.rangeEmpty()) << "a Q table says nothing about rewards";
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The paper's crawler worlds (Figures 9 and 10) solved by core's planner:
// the greedy gait from the start and its speed (average reward of the cycle).
#include "world_test_support.h"

namespace crawlerlab {
namespace {

using testing::GreedyWalk;
using testing::optimal;
using testing::preset;
using testing::solve;

core::PolicyCycle gait(const char* name, core::Value gamma) {
    const World w = preset(name);
    const testing::Solution v = solve(w, optimal(gamma, 1e-4f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    return GreedyWalk(w, v.values, gamma).cycleFrom(w.start);
}

TEST(WorldOraclePaper, FlatWithGamma095LearnsTheOptimalTenStepGait) {
    const core::PolicyCycle c = gait("flat", 0.95f);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 10);
    EXPECT_NEAR(c.averageReward, 0.4, 1e-5);
}

TEST(WorldOraclePaper, FlatWithGamma09LearnsTheSubOptimalEightStepGait) {
    const core::PolicyCycle c = gait("flat", 0.9f);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 8);
    EXPECT_NEAR(c.averageReward, 0.375, 1e-5);
}

// Deep snow: left in row 4 (+2 each), up to row 1, right in row 1 (0), down
// again: 4 lefts and 4 rights, 3 ups and 3 downs, +8 in 14 steps = 4/7. No
// cycle does better: rights cost in rows 2-4, so they are taken in rows 0-1,
// and each visit to row 4 costs at least 6 vertical moves for at most 4 lefts.
TEST(WorldOraclePaper, RoughWithGamma095LearnsTheFourteenStepDeepSnowGait) {
    const core::PolicyCycle c = gait("rough", 0.95f);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 14);
    EXPECT_NEAR(c.averageReward, 4.0 / 7.0, 1e-5);
    EXPECT_NEAR(c.totalReward, 8, 1e-4);
}

TEST(WorldOraclePaper, FlatWithGamma1StopsAsDivergingInFiniteTime) {
    core::PlannerOptions o = optimal(1.0f, 1e-4f);
    o.maxSweeps = 100000;
    const testing::Solution v = solve(preset("flat"), o);
    EXPECT_EQ(v.stop, core::StopReason::Diverging);
    EXPECT_LT(v.sweeps, 1000);
}

TEST(WorldOraclePaper, InPlaceAndSynchronousSweepsReachTheSameValues) {
    for (const char* name : {"flat", "rough", "sutton-3.5", "cliff", "windy", "aima-4x3", "frozenlake-4x4"}) {
        const World w = preset(name);
        const core::Value gamma = 0.9f;
        const testing::Solution sync = solve(w, optimal(gamma, 1e-6f, core::SweepMode::Synchronous));
        const testing::Solution inplace = solve(w, optimal(gamma, 1e-6f, core::SweepMode::InPlace));
        EXPECT_EQ(sync.stop, core::StopReason::Converged) << name;
        EXPECT_EQ(inplace.stop, core::StopReason::Converged) << name;
        EXPECT_LE(inplace.sweeps, sync.sweeps) << name << ": Gauss-Seidel should not be slower";
        for (size_t s = 0; s < sync.values.size(); ++s)
            EXPECT_NEAR(sync.values[s], inplace.values[s], 1e-4) << name << " state " << s;
    }
}

}  // namespace
}  // namespace crawlerlab

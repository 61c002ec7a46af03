// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Surfaces change the crawler's physics, and so the gait value iteration
// learns: the paper's robot found different cycles on a carpet and a
// slippery table (Figure 7) and needs high lifts in deep snow (Figure 10).
// Geometry: the CS188 preset (see crawler_kinematics_test.cpp for its tip formula).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/crawler_kinematics.h"
#include "core/policy_cycle.h"
#include "core/value_iteration.h"

using namespace crawlerlab::core;

namespace {
StateId cell(int row, int col) { return row * 13 + col; }

CrawlerConfig on(const Surface& surface, int subSteps = 1) {
    CrawlerConfig c = cs188Crawler();
    c.surface = surface;
    c.subSteps = subSteps;
    return c;
}

struct Gait {
    PolicyCycle cycle;
    std::vector<StateId> states;
    std::vector<uint8_t> actions;
};

// Tabulates E[R(s,a)], plans with gamma 0.9 and follows the greedy policy from the start.
Gait learnedGait(const CrawlerConfig& c) {
    const StateId n = stateCount(c);
    std::vector<Value> rewards(n * kActionCount), a(n), b(n), modelReward(n * kActionCount);
    std::vector<StateId> next(n * kActionCount);
    std::vector<ActionMask> policy(n);
    tabulateCrawlerRewards(c, rewards.data());
    const GridWorld world = crawlerGridWorld(c, rewards.data());
    EXPECT_EQ(validateWorld(world), WorldError::None);
    PlannerOptions options;
    options.gamma = 0.9f;
    options.theta = 1e-6f;
    ValueIterationPlanner planner(world, options, a.data(), b.data(), nullptr);  // γ < 1
    EXPECT_EQ(planner.run(), StopReason::Converged);
    greedyPolicy(world, planner.values(), options.gamma, policy.data());
    buildDeterministicModel(world, next.data(), modelReward.data());
    const DeterministicModel model = {n, next.data(), modelReward.data()};
    Gait g;
    g.cycle = findPolicyCycle(model, policy.data(), c.start);
    g.states.resize(n);
    g.actions.resize(n);
    const int32_t k = listPolicyCycle(model, policy.data(), g.cycle, g.states.data(), g.actions.data(), n);
    g.states.resize(k);
    g.actions.resize(k);
    return g;
}

bool sameGait(const Gait& x, const Gait& y) { return x.states == y.states && x.actions == y.actions; }
}  // namespace

TEST(CrawlerSurface, NamesRoundTrip) {
    SurfaceKind k;
    for (SurfaceKind s : {SurfaceKind::Carpet, SurfaceKind::Table, SurfaceKind::Snow}) {
        ASSERT_TRUE(surfaceFromName(surfaceName(s), &k));
        EXPECT_EQ(k, s);
    }
    EXPECT_FALSE(surfaceFromName("ice", &k));
    EXPECT_STREQ(surfaceName(SurfaceKind::Snow), "snow");
}

TEST(CrawlerSurface, ATableTipOutsideItsFrictionConeGainsOnlyOneMinusSlipOfItsStroke) {
    // Hand at -150 degrees pushes 55 degrees off the vertical, far outside a
    // 0.35 rad cone: the body gains (1 - 0.75) of carpet's -3.0023.
    const Value carpet = moveDisplacement(on(carpetSurface()), cell(0, 0), Down);
    EXPECT_NEAR(moveDisplacement(on(tableSurface(0.75f, 0.35f)), cell(0, 0), Down), 0.25f * carpet, 1e-5f);
    EXPECT_NEAR(carpet, -3.0023f, 1e-3f);
}

TEST(CrawlerSurface, ATableTipPushingNearlyStraightDownGrips) {
    // Hand -87.5 degrees with the body tilted ~12 degrees: about 15 degrees
    // (0.27 rad) off the vertical, inside the 0.35 rad cone.
    const Value carpet = moveDisplacement(on(carpetSurface()), cell(1, 5), Up);
    EXPECT_NE(carpet, 0);
    EXPECT_FLOAT_EQ(moveDisplacement(on(tableSurface(0.75f, 0.35f)), cell(1, 5), Up), carpet);
}

TEST(CrawlerSurface, AZeroFrictionTableSlipsEveryStrokeByTheSameFraction) {
    const CrawlerConfig carpet = on(carpetSurface(), 4), ice = on(tableSurface(0.4f, 0), 4);
    for (StateId s = 0; s < stateCount(carpet); ++s)
        for (int a = 0; a < kActionCount; ++a)
            EXPECT_NEAR(moveDisplacement(ice, s, a), 0.6f * moveDisplacement(carpet, s, a), 1e-4f);
}

TEST(CrawlerSurface, SnowDragsTheBodyBackWhenTheTipPloughsAboveTheHardGround) {
    // (3, 4) -> (3, 5): tip (132.5408, -7.2239) -> (141.2315, -7.7935). On
    // carpet that is the -8.709 shove; in 12-deep snow the tip never reaches
    // the ground, it ploughs 8.6907 sideways and drags the body 0.5 * 8.6907 back.
    const CrawlerConfig snow = on(snowSurface(12, 0.5f));
    EXPECT_NEAR(moveDisplacement(snow, cell(3, 4), Right), -4.3454f, 1e-3f);
    // Ploughing the other way is resisted as well.
    EXPECT_NEAR(moveDisplacement(snow, cell(3, 5), Left), -4.3454f, 1e-3f);
}

TEST(CrawlerSurface, ATipAboveTheSnowLineMovesFreely) {
    const CrawlerConfig snow = on(snowSurface(12, 0.5f), 8);
    for (int col = 0; col < 12; ++col) EXPECT_EQ(moveDisplacement(snow, cell(4, col), Right), 0) << col;
}

TEST(CrawlerSurface, ATipOnTheGroundUnderTheSnowPushesWithItsReachAtThatDepth) {
    // (0, 6) -> (0, 5): |p| = 145.1669 -> 137.0222, both below z = -12.
    // Tilted until the tip is 12 deep, it stands sqrt(|p|^2 - 144) ahead:
    // 144.6701 -> 136.4958, so the body moves 8.1743 (8.1447 on carpet).
    const CrawlerConfig snow = on(snowSurface(12, 0.5f));
    EXPECT_NEAR(moveDisplacement(snow, cell(0, 6), Left), 8.1743f, 1e-3f);
    const CrawlerPose p = crawlerPose(snow, cell(0, 6), 0);
    EXPECT_TRUE(p.contact);
    EXPECT_NEAR(p.tip.z, -12, 1e-3f);
    EXPECT_NEAR(p.tip.x, 144.6701f, 1e-3f);
}

TEST(CrawlerSurface, TabulatedRewardsAreZeroWhereTheJointLimitBlocksTheMove) {
    const CrawlerConfig c = on(snowSurface(), 8);
    std::vector<Value> r(stateCount(c) * kActionCount, 99);
    tabulateCrawlerRewards(c, r.data());
    EXPECT_EQ(r[cell(0, 0) * kActionCount + Up], 0);
    EXPECT_EQ(r[cell(0, 0) * kActionCount + Left], 0);
    EXPECT_EQ(r[cell(8, 12) * kActionCount + Right], 0);
    for (Value v : r) EXPECT_NE(v, 99);
}

TEST(CrawlerSurface, ValueIterationFindsDifferentGaitsOnCarpetTableAndSnow) {
    const Gait carpet = learnedGait(on(carpetSurface(), 8));
    const Gait table = learnedGait(on(tableSurface(), 8));
    const Gait snow = learnedGait(on(snowSurface(), 8));
    for (const Gait* g : {&carpet, &table, &snow}) {
        ASSERT_TRUE(g->cycle.found);
        EXPECT_GT(g->cycle.averageReward, 0);  // every surface still gets the robot going forward
    }
    EXPECT_FALSE(sameGait(carpet, table));
    EXPECT_FALSE(sameGait(carpet, snow));
    EXPECT_FALSE(sameGait(table, snow));
    // The figures docs/crawler-model.md quotes: carpet sweeps the hand over
    // five buckets with the arm one bucket down, the table shortens the
    // stroke to the part inside its friction cone, and snow reaches down to
    // the bottom row to find the ground and lifts the arm to swing back.
    EXPECT_EQ(carpet.cycle.length, 10);
    EXPECT_EQ(table.cycle.length, 8);
    EXPECT_EQ(snow.cycle.length, 20);
    EXPECT_GT(carpet.cycle.averageReward, table.cycle.averageReward);
    EXPECT_GT(table.cycle.averageReward, snow.cycle.averageReward);
}

TEST(CrawlerSurface, TheCs188PresetLearnsAForwardGaitToo) {
    const Gait g = learnedGait(cs188Crawler());
    ASSERT_TRUE(g.cycle.found);
    EXPECT_EQ(g.cycle.length, 10);
    EXPECT_NEAR(g.cycle.averageReward, 3.368f, 1e-3f);
}

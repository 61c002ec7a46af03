// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Value iteration at γ = 1 (solve and evaluate, through planWorld): worlds whose values converge, however slowly,
// converge to the right values, and worlds whose values grow or fall without bound are caught by a proof
// (core/divergence_proof.h), also on a grid of a million states. The exact values come from
// tests/sdk/gamma_one_reference.py, which implements the transition rule on its own and solves the random
// policy's linear equations in rational numbers (and value iteration in double for the optimal values):
//   cliff random V(start) = -65375.1303988, windy random V(start) = -6184.3119777,
//   frozenlake-4x4 optimal V(start) = 0.8235293988.
#include <gtest/gtest.h>

#include "sdk/planning.h"
#include "world_test_support.h"

namespace crawlerlab {
namespace {

using core::Backup;
using core::StopReason;
using testing::preset;

PlanReport plan(const World& w, Backup backup, core::Value gamma, core::Value theta = 1e-4f) {
    core::PlannerOptions o;
    o.gamma = gamma;
    o.backup = backup;
    o.theta = theta;
    return planWorld(w, o);
}

core::Value startValue(const World& w, const PlanReport& r) {
    return r.values[static_cast<size_t>(w.start)];
}

// The random walk on the cliff takes 65 375 moves on average to reach the goal: the residual shrinks by a
// factor of about 0.99984 a sweep, which once looked like divergence, and float sweeps rest 16 short of the
// value; the double-precision sweeps after them get within θ / (1 - 0.99984) = 0.64 of it.
TEST(WorldGammaOne, TheRandomWalkOnTheCliffConvergesToItsExactValue) {
    const World w = preset("cliff");
    const PlanReport r = plan(w, Backup::RandomPolicy, 1);
    EXPECT_EQ(r.stop, StopReason::Converged);
    EXPECT_NEAR(startValue(w, r), -65375.1304, 1.0);
    EXPECT_LE(r.residual, 1e-4f);
}

TEST(WorldGammaOne, TheRandomWalkOnTheWindyGridConvergesToItsExactValue) {
    const World w = preset("windy");
    const PlanReport r = plan(w, Backup::RandomPolicy, 1);
    EXPECT_EQ(r.stop, StopReason::Converged);
    EXPECT_NEAR(startValue(w, r), -6184.3120, 1.0);
}

// θ = 0 once looked like divergence ("residual 0"): now the sweeps go on in double until nothing changes. The
// residual shrinks by about 0.96 a sweep here, so the error is within 25 θ, plus 1e-6 for the world's slip of
// 2/3, which a float holds only to 1e-8 (amplified by the walk's length).
TEST(WorldGammaOne, FrozenLakeAtGammaOneConvergesForAnyThetaDownToZero) {
    const World w = preset("frozenlake-4x4");
    for (const core::Value theta : {1e-7f, 0.0f}) {
        const PlanReport r = plan(w, Backup::Optimal, 1, theta);
        EXPECT_EQ(r.stop, StopReason::Converged) << theta;
        EXPECT_NEAR(startValue(w, r), 0.8235294, 25 * theta + 1e-6) << theta;
    }
}

// Every move pays 1 and nothing ends: one sweep shows every state gaining with no way out, whatever the grid's
// size (the old bound, states x rewards, would have taken a million sweeps here).
TEST(WorldGammaOne, AMillionStatesPayingOneEverywhereDivergeAtOnce) {
    World w = World::blank(1024, 1024);
    w.edges = core::EdgeRule::Bounce;
    for (core::Value& r : w.rewards) r = 1;
    const PlanReport r = plan(w, Backup::Optimal, 1);
    EXPECT_EQ(r.stop, StopReason::Diverging);
    EXPECT_EQ(r.divergence, 1);
    EXPECT_LE(r.sweeps, 2);
}

// A corridor to its terminal whose moves each cost 1e38, a finite reward: by hand V = -1e38 per step left, so
// three steps (-3e38) fit a float and four (-4e38) do not. That is an overflow of finite values, not a divergence
// (which says the values have no limit), and no divergence proof is claimed.
TEST(WorldGammaOne, FiniteValuesPastTheFloatRangeAreAnOverflowNotADivergence) {
    for (const int cells : {4, 5}) {
        World w = World::blank(1, cells);
        w.cells[w.stateAt(0, cells - 1)] = core::CellKind::Terminal;
        for (int c = 0; c + 1 < cells; ++c) w.reward(0, c, core::Right) = -1e38f;
        const PlanReport r = plan(w, Backup::Optimal, 1);
        if (cells == 4) {
            EXPECT_EQ(r.stop, StopReason::Converged);
            EXPECT_FLOAT_EQ(r.values[0], -3e38f);
        } else {
            EXPECT_EQ(r.stop, StopReason::Overflow);
            EXPECT_EQ(r.divergence, 0);
        }
    }
}

// Slip makes every move random; a proof must not need a cycle of one policy.
TEST(WorldGammaOne, ASlipperyWorldWithoutEndDivergesUpOrDownWithItsRewards) {
    World w = World::blank(3, 3);
    w.edges = core::EdgeRule::Bounce;
    w.slip = 0.5f;
    for (const core::Value reward : {0.25f, -0.25f}) {
        for (core::Value& r : w.rewards) r = reward;
        for (const Backup backup : {Backup::Optimal, Backup::RandomPolicy}) {
            const PlanReport r = plan(w, backup, 1);
            EXPECT_EQ(r.stop, StopReason::Diverging) << reward;
            EXPECT_EQ(r.divergence, reward > 0 ? 1 : -1) << reward;
        }
    }
}

// A gait that pays in bursts: right pays 3, left takes 1 back, a cycle of gain 1 a move in the 1 x 2 corridor. No
// single sweep gains in both cells at once (their values leapfrog), but the greedy policy's cycle proves it.
TEST(WorldGammaOne, ACycleThatPaysInBurstsIsProvedByTheGreedyPolicysCycle) {
    World w = World::blank(1, 2);
    w.reward(0, 0, core::Right) = 3;
    w.reward(0, 1, core::Left) = -1;
    const PlanReport r = plan(w, Backup::Optimal, 1);
    EXPECT_EQ(r.stop, StopReason::Diverging);
    EXPECT_EQ(r.divergence, 1);
    // A given policy that pays -1 and 0.5 in turn loses without bound; the optimal one would not move at all.
    w.reward(0, 0, core::Right) = 0.5f;
    const std::vector<core::ActionMask> policy = {core::actionBit(core::Right), core::actionBit(core::Left)};
    core::PlannerOptions o;
    o.gamma = 1;
    o.backup = Backup::GivenPolicy;
    o.policy = policy.data();
    const PlanReport given = planWorld(w, o);
    EXPECT_EQ(given.stop, StopReason::Diverging);
    EXPECT_EQ(given.divergence, -1);
}

// Large rewards are not divergence: V = r / (1 - γ) = 2e31 is far inside the float range (3.4e38).
TEST(WorldGammaOne, AHugeRewardBelowGammaOneConverges) {
    World w = World::blank(1, 2);
    w.reward(0, 0, core::Right) = 1e31f;
    w.reward(0, 1, core::Left) = 1e31f;
    const PlanReport r = plan(w, Backup::Optimal, 0.5f);
    EXPECT_EQ(r.stop, StopReason::Converged);
    EXPECT_FLOAT_EQ(r.values[0], 2e31f);
}

}  // namespace
}  // namespace crawlerlab

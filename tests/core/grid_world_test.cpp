// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include "core/grid_world.h"
#include "core/sampling.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeWorld;

namespace {
// Probability of reaching `next` from (s, a), summed over outcomes.
Value probabilityOf(const GridWorld& w, StateId s, int a, StateId next) {
    Outcome out[kMaxOutcomes];
    const int n = transitionOutcomes(w, s, a, out);
    Value p = 0;
    for (int i = 0; i < n; ++i)
        if (out[i].next == next) p += out[i].probability;
    return p;
}
}  // namespace

TEST(GridWorld, BlockEdgesRemoveMovesOffTheGridAndIntoWalls) {
    auto w = makeWorld({"S#.", "...", "..."});
    EXPECT_EQ(availableActions(w.world, w.at(0, 0)), actionBit(Down));
    EXPECT_EQ(availableActions(w.world, w.at(1, 1)), 0xF & ~actionBit(Up));
    EXPECT_EQ(availableActions(w.world, w.at(0, 1)), 0) << "a wall has no actions";
}

TEST(GridWorld, BounceEdgesKeepEveryMoveAndStayInPlace) {
    auto w = makeWorld({"S#.", "...", "..."}, EdgeRule::Bounce);
    EXPECT_EQ(availableActions(w.world, w.at(0, 0)), 0xF);
    EXPECT_EQ(intendedOutcome(w.world, w.at(0, 0), Right).next, w.at(0, 0)) << "into the wall";
    EXPECT_EQ(intendedOutcome(w.world, w.at(0, 0), Up).next, w.at(0, 0)) << "off the grid";
}

TEST(GridWorld, TerminalsHaveNoActions) {
    auto w = makeWorld({"S.T"}, EdgeRule::Bounce);
    EXPECT_EQ(availableActions(w.world, w.at(0, 2)), 0);
    Outcome out[kMaxOutcomes];
    EXPECT_EQ(transitionOutcomes(w.world, w.at(0, 2), Left, out), 0);
}

TEST(GridWorld, RewardIsTableRewardPlusArrivalReward) {
    auto w = makeWorld({"S..", "..."});
    w.reward(0, 0, Right) = 2;
    w.arrive.assign(6, 0);
    w.arrive[w.at(0, 1)] = 5;
    w.refresh();
    const Outcome o = intendedOutcome(w.world, w.at(0, 0), Right);
    EXPECT_EQ(o.next, w.at(0, 1));
    EXPECT_FLOAT_EQ(o.reward, 7);
}

TEST(GridWorld, SlipSplitsHalfToEachPerpendicularDirection) {
    auto w = makeWorld({"...", ".S.", "..."}, EdgeRule::Bounce);
    w.world.slip = 0.2f;
    const StateId s = w.at(1, 1);
    EXPECT_FLOAT_EQ(probabilityOf(w.world, s, Up, w.at(0, 1)), 0.8f);
    EXPECT_FLOAT_EQ(probabilityOf(w.world, s, Up, w.at(1, 0)), 0.1f);
    EXPECT_FLOAT_EQ(probabilityOf(w.world, s, Up, w.at(1, 2)), 0.1f);
}

TEST(GridWorld, SlipIntoTheEdgeStaysAndOutcomesAreMerged) {
    // FrozenLake's corner: from (0,0) "left" slips up (stays) or down.
    auto w = makeWorld({"S.", ".."}, EdgeRule::Bounce);
    w.world.slip = 2.0f / 3;
    Outcome out[kMaxOutcomes];
    const int n = transitionOutcomes(w.world, 0, Left, out);
    EXPECT_EQ(n, 2) << "left and up both stay in place and merge";
    EXPECT_NEAR(probabilityOf(w.world, 0, Left, 0), 2.0 / 3, 1e-6);
    EXPECT_NEAR(probabilityOf(w.world, 0, Left, w.at(1, 0)), 1.0 / 3, 1e-6);
}

TEST(GridWorld, WindPushesUpByTheColumnOfTheOriginAndStopsAtTheTop) {
    auto w = makeWorld({"....", "....", "....", "S..."}, EdgeRule::Bounce);
    w.wind = {0, 2, 5, 0};
    w.refresh();
    EXPECT_EQ(intendedOutcome(w.world, w.at(3, 0), Right).next, w.at(3, 1)) << "wind of column 0 is 0";
    EXPECT_EQ(intendedOutcome(w.world, w.at(3, 1), Right).next, w.at(1, 2)) << "pushed up 2 from column 1";
    EXPECT_EQ(intendedOutcome(w.world, w.at(3, 2), Right).next, w.at(0, 3)) << "5 stops at the top row";
}

TEST(GridWorld, WindStopsBelowAWall) {
    auto w = makeWorld({"..", "#.", "S."}, EdgeRule::Bounce);
    w.wind = {3, 0};
    w.refresh();
    EXPECT_EQ(intendedOutcome(w.world, w.at(2, 0), Up).next, w.at(2, 0));
}

TEST(GridWorld, CliffSendsToStartAndPaysItsArrivalReward) {
    auto w = crawlerlab::testing::makeCliff();
    const Outcome o = intendedOutcome(w.world, w.at(3, 0), Right);
    EXPECT_EQ(o.next, w.world.start);
    EXPECT_FLOAT_EQ(o.reward, -100);
}

TEST(GridWorld, JumpTakesEveryActionToItsTargetIgnoringEdges) {
    auto w = makeWorld({"S....", ".....", "....."});
    w.jumps.push_back({w.at(0, 1), w.at(2, 1), 10});
    w.world.slip = 0.5f;
    w.refresh();
    EXPECT_EQ(availableActions(w.world, w.at(0, 1)), 0xF) << "even up, off the grid, with block edges";
    for (int a = 0; a < kActionCount; ++a) {
        Outcome out[kMaxOutcomes];
        ASSERT_EQ(transitionOutcomes(w.world, w.at(0, 1), a, out), 1);
        EXPECT_EQ(out[0].next, w.at(2, 1));
        EXPECT_FLOAT_EQ(out[0].probability, 1);
        EXPECT_FLOAT_EQ(out[0].reward, 10);
    }
}

TEST(GridWorld, ValidationRejectsBrokenStructure) {
    auto w = makeWorld({"S.", ".."});
    EXPECT_EQ(validateWorld(w.world), WorldError::None);
    w.world.start = 9;
    EXPECT_EQ(validateWorld(w.world), WorldError::BadStart);
    w.world.start = 0;
    w.world.slip = 1.5f;
    EXPECT_EQ(validateWorld(w.world), WorldError::BadSlip);
    w.world.slip = 0;
    w.jumps.push_back({0, 7, 1});
    w.refresh();
    EXPECT_EQ(validateWorld(w.world), WorldError::BadJump);
}

// An episode ends in a terminal: a jump leaving one would give it actions for a planner and none for a learner.
TEST(GridWorld, ValidationRejectsAJumpFromATerminal) {
    auto w = makeWorld({"S.", ".T"});
    w.jumps.push_back({w.at(0, 1), w.at(1, 0), 1});
    w.refresh();
    EXPECT_EQ(validateWorld(w.world), WorldError::None);
    w.jumps.push_back({w.at(1, 1), w.at(0, 0), 1});
    w.refresh();
    EXPECT_EQ(validateWorld(w.world), WorldError::BadJump);
}

TEST(GridWorld, OnlyWorldsWithoutSlipWindJumpsAndCliffsArePlain) {
    auto w = makeWorld({"S.", ".."});
    EXPECT_TRUE(isPlainDeterministic(w.world));
    w.world.slip = 0.1f;
    EXPECT_FALSE(isPlainDeterministic(w.world));
    EXPECT_FALSE(isPlainDeterministic(crawlerlab::testing::makeCliff().world));
}


TEST(GridWorld, SampledTransitionsFollowTheOutcomeProbabilities) {
    auto w = makeWorld({"...", ".S.", "..."}, EdgeRule::Bounce);
    w.world.slip = 0.2f;
    Rng rng(12);
    int up = 0, left = 0, right = 0;
    for (int i = 0; i < 20000; ++i) {
        const StateId n = sampleTransition(w.world, w.at(1, 1), Up, rng).next;
        up += n == w.at(0, 1);
        left += n == w.at(1, 0);
        right += n == w.at(1, 2);
    }
    EXPECT_EQ(up + left + right, 20000);
    EXPECT_NEAR(up / 20000.0, 0.8, 0.012);
    EXPECT_NEAR(left / 20000.0, 0.1, 0.009);
    EXPECT_EQ(sampleTransition(w.world, w.at(1, 1), Up, rng).reward, 0);
}

TEST(GridWorld, DeterministicTransitionsDrawNoRandomNumber) {
    auto w = makeWorld({"S.."});
    Rng a(5), b(5);
    sampleTransition(w.world, 0, Right, a);
    EXPECT_EQ(a.next(), b.next());
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <vector>

#include "core/policy_cycle.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeWorld;

namespace {
struct Model {
    std::vector<StateId> next;
    std::vector<Value> reward;
    DeterministicModel view;
    explicit Model(const GridWorld& w) : next(stateCount(w) * kActionCount), reward(next.size()) {
        buildDeterministicModel(w, next.data(), reward.data());
        view = {stateCount(w), next.data(), reward.data()};
    }
};
}  // namespace

TEST(PolicyCycle, FindsTheSquareGaitOfTable1AndItsAverageReward) {
    // The paper's Table 1: right, down, left (reward 1), up on a 2x2 grid.
    auto w = makeWorld({"S.", ".."});
    w.reward(1, 1, Left) = 1;
    Model m(w.world);
    const ActionMask policy[4] = {actionBit(Right), actionBit(Down), actionBit(Up), actionBit(Left)};
    const PolicyCycle c = findPolicyCycle(m.view, policy, 0);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 4);
    EXPECT_EQ(c.leadIn, 0);
    EXPECT_FLOAT_EQ(c.averageReward, 0.25f);
    StateId states[4];
    uint8_t actions[4];
    ASSERT_EQ(listPolicyCycle(m.view, policy, c, states, actions, 4), 4);
    EXPECT_EQ(states[1], 1);
    EXPECT_EQ(actions[2], Left);
}

TEST(PolicyCycle, CountsTheLeadInBeforeTheCycle) {
    // 1x4 corridor: right, right, then bounce between cells 2 and 3.
    auto w = makeWorld({"S..."});
    w.reward(0, 2, Right) = 6;
    w.reward(0, 3, Left) = -3;
    Model m(w.world);
    const ActionMask policy[4] = {actionBit(Right), actionBit(Right), actionBit(Right), actionBit(Left)};
    const PolicyCycle c = findPolicyCycle(m.view, policy, 0);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.leadIn, 2);
    EXPECT_EQ(c.length, 2);
    EXPECT_EQ(c.entry, 2);
    EXPECT_FLOAT_EQ(c.averageReward, 1.5f);
}

TEST(PolicyCycle, StandingStillIsACycleOfLengthOne) {
    auto w = makeWorld({"S."}, EdgeRule::Bounce);
    w.reward(0, 0, Up) = 2;
    Model m(w.world);
    const ActionMask policy[2] = {actionBit(Up), actionBit(Up)};
    const PolicyCycle c = findPolicyCycle(m.view, policy, 0);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 1);
    EXPECT_FLOAT_EQ(c.averageReward, 2);
}

TEST(PolicyCycle, APathIntoATerminalHasNoCycle) {
    auto w = makeWorld({"S.T"});
    Model m(w.world);
    const ActionMask policy[3] = {actionBit(Right), actionBit(Right), 0};
    EXPECT_FALSE(findPolicyCycle(m.view, policy, 0).found);
}

TEST(PolicyCycle, UsesTheFirstTiedActionInTheDocumentedOrder) {
    auto w = makeWorld({"S.", ".."});
    Model m(w.world);
    // State 0 ties down and right: down (index 1) comes before right (index 3).
    const ActionMask policy[4] = {static_cast<ActionMask>(actionBit(Down) | actionBit(Right)), actionBit(Left),
                                  actionBit(Up), actionBit(Up)};
    const PolicyCycle c = findPolicyCycle(m.view, policy, 0);
    ASSERT_TRUE(c.found);
    EXPECT_EQ(c.length, 2) << "0 -> down -> 2 -> up -> 0";
}

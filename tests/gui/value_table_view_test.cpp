// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The value table on hand-made snapshots: what it claims without a model,
// and the cycle it computes with one.
#include "app/gui/run/value_table_view.h"

#include "gui_test_support.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
RunSnapshot uniformSnapshot(int states, core::ActionMask policy, core::StateId state) {
    RunSnapshot snapshot;
    snapshot.agent.values.assign(states, 1.0f);
    snapshot.agent.policy.assign(states, policy);
    snapshot.state = state;
    return snapshot;
}
}  // namespace

TEST(ValueTableView, WithoutAModelItClaimsNoCycle) {
    ValueTableView view;
    view.resize(640, 560);
    view.showSnapshot(uniformSnapshot(25, core::actionBit(core::Right), 0), nullptr, 5, 5);
    EXPECT_FALSE(view.hasCycle());
    EXPECT_TRUE(view.caption().contains("No model"));
    EXPECT_FALSE(view.grab().isNull());
}

TEST(ValueTableView, FindsTheCycleOfAPolicyWithTheModel) {
    QString error;
    const std::optional<World> flat = loadWorld("preset:flat", &error);
    ASSERT_TRUE(flat) << error.toStdString();
    // Everywhere down, except right in the bottom row: a path that ends at the bottom-right corner,
    // where down is blocked; a policy without an available action ends the path.
    RunSnapshot snapshot = uniformSnapshot(25, core::actionBit(core::Down), 0);
    for (int col = 0; col < 5; ++col) snapshot.agent.policy[20 + col] = core::actionBit(core::Right);
    snapshot.agent.policy[24] = core::actionBit(core::Up);
    snapshot.agent.policy[19] = core::actionBit(core::Down);
    ValueTableView view;
    view.resize(640, 560);
    view.showSnapshot(snapshot, &*flat, 5, 5);
    ASSERT_TRUE(view.hasCycle());
    EXPECT_EQ(view.cycle().cycle.length, 2);  // (3,4) down to (4,4), up again
    EXPECT_TRUE(view.caption().contains("2 steps"));
}

TEST(ValueTableView, TheQViewNeedsQ) {
    ValueTableView view;
    view.showSnapshot(uniformSnapshot(4, 0, 0), nullptr, 2, 2);
    EXPECT_FALSE(view.hasQ());
    RunSnapshot withQ = uniformSnapshot(4, 0, 0);
    withQ.agent.q.assign(16, 0.5f);
    // A Q worked out from V (value iteration's) is no learned Q: the view does not offer it.
    view.showSnapshot(withQ, nullptr, 2, 2);
    EXPECT_FALSE(view.hasQ());
    withQ.agent.learnsQ = true;
    view.showSnapshot(withQ, nullptr, 2, 2);
    EXPECT_TRUE(view.hasQ());
}

}  // namespace crawlerlab::gui::testing

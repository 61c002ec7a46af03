// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Published values of the textbook presets, reproduced by core's planner:
// Sutton & Barto (2018) Figures 3.2, 3.5, 4.1, Examples 6.5 and 6.6;
// Russell & Norvig Figure 17.3; Gymnasium FrozenLake.
#include <cmath>

#include "world_test_support.h"

namespace crawlerlab {
namespace {

using testing::GreedyWalk;
using testing::optimal;
using testing::preset;
using testing::solve;

void expectRow(const World& w, const testing::Solution& v, int row, const std::vector<double>& expected,
               double tolerance) {
    for (int c = 0; c < static_cast<int>(expected.size()); ++c)
        if (!std::isnan(expected[static_cast<size_t>(c)])) {
            EXPECT_NEAR(v.at(w, row, c), expected[static_cast<size_t>(c)], tolerance) << "(" << row << "," << c << ")";
        }
}

core::PlannerOptions randomPolicy(core::Value gamma, core::Value theta) {
    core::PlannerOptions o = optimal(gamma, theta);
    o.backup = core::Backup::RandomPolicy;
    return o;
}

TEST(WorldOracleBooks, SuttonFigure35OptimalValues) {
    const World w = preset("sutton-3.5");
    const testing::Solution v = solve(w, optimal(0.9f, 1e-5f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    expectRow(w, v, 0, {22.0, 24.4, 22.0, 19.4, 17.5}, 0.05);
    expectRow(w, v, 4, {14.4, 16.0, 14.4, 13.0, 11.7}, 0.05);
}

TEST(WorldOracleBooks, SuttonFigure32RandomPolicyValues) {
    const World w = preset("sutton-3.5");
    const testing::Solution v = solve(w, randomPolicy(0.9f, 1e-5f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    expectRow(w, v, 0, {3.3, 8.8, 4.4, 5.3, 1.5}, 0.05);
    expectRow(w, v, 4, {-1.9, -1.3, -1.2, -1.4, -2.0}, 0.05);
}

TEST(WorldOracleBooks, SuttonFigure41RandomPolicyConvergesWithGamma1) {
    const World w = preset("sutton-4.1");
    const testing::Solution v = solve(w, randomPolicy(1.0f, 1e-4f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    expectRow(w, v, 0, {0, -14, -20, -22}, 0.05);
    expectRow(w, v, 1, {-14, -18, -20, -20}, 0.05);
    expectRow(w, v, 2, {-20, -20, -18, -14}, 0.05);
    expectRow(w, v, 3, {-22, -20, -14, 0}, 0.05);
}

// Regression: setOptions() once reset the progress baseline so that no later
// sweep counted as an improvement, and with gamma = 1 the planner stopped as
// Diverging at sweep 39 on a world that converges at sweep 173.
TEST(WorldOracleBooks, ChangingOptionsBetweenSweepsStillConverges) {
    const World w = preset("sutton-4.1");
    std::vector<core::Value> first(16), second(16);
    std::vector<uint8_t> marks(16);
    const core::PlannerOptions o = randomPolicy(1.0f, 1e-4f);
    core::ValueIterationPlanner planner(w.view(), o, first.data(), second.data(), marks.data());
    for (int k = 0; k < 20; ++k) planner.step();
    planner.setOptions(o);  // as the GUI does when a slider moves between "next iteration" clicks
    EXPECT_EQ(planner.run(), core::StopReason::Converged);
    EXPECT_NEAR(planner.values()[1], -14, 0.05);
}

TEST(WorldOracleBooks, CliffWalkingOptimalPathTakesThirteenSteps) {
    const World w = preset("cliff");
    const testing::Solution v = solve(w, optimal(1.0f, 1e-5f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    EXPECT_NEAR(v.at(w, 3, 0), -13, 1e-4);
    EXPECT_EQ(GreedyWalk(w, v.values, 1.0f).stepsToEnd(w.start), 13);
}

TEST(WorldOracleBooks, WindyGridworldOptimalPathTakesFifteenSteps) {
    const World w = preset("windy");
    const testing::Solution v = solve(w, optimal(1.0f, 1e-5f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    EXPECT_NEAR(v.at(w, 3, 0), -15, 1e-4);
    EXPECT_EQ(GreedyWalk(w, v.values, 1.0f).stepsToEnd(w.start), 15);
}

TEST(WorldOracleBooks, RussellNorvigFigure173Utilities) {
    const World w = preset("aima-4x3");
    const testing::Solution v = solve(w, optimal(1.0f, 1e-6f));
    EXPECT_EQ(v.stop, core::StopReason::Converged);
    const double wall = std::nan("");
    expectRow(w, v, 0, {0.812, 0.868, 0.918}, 0.002);
    expectRow(w, v, 1, {0.762, wall, 0.660}, 0.002);
    expectRow(w, v, 2, {0.705, 0.655, 0.611, 0.388}, 0.002);
}

// Second method: tests/sdk/frozenlake_reference.py, value iteration in plain
// Python over the transition table built exactly as Gymnasium's
// frozen_lake.py builds it (double precision, to 1e-13), prints 0.542026.
TEST(WorldOracleBooks, FrozenLake4x4OptimalValueOfTheStart) {
    const World w = preset("frozenlake-4x4");
    const testing::Solution v = solve(w, optimal(0.99f, 1e-7f));
    EXPECT_NE(v.stop, core::StopReason::Diverging);
    EXPECT_NEAR(v.at(w, 0, 0), 0.542, 0.002);
    EXPECT_NEAR(v.at(w, 0, 0), 0.542026, 2e-4);
}

// No published figure: 0.414640 is from tests/sdk/frozenlake_reference.py (see above).
TEST(WorldOracleBooks, FrozenLake8x8OptimalValueOfTheStart) {
    const World w = preset("frozenlake-8x8");
    const testing::Solution v = solve(w, optimal(0.99f, 1e-7f));
    EXPECT_NE(v.stop, core::StopReason::Diverging);
    EXPECT_NEAR(v.at(w, 0, 0), 0.414640, 5e-4);
}

}  // namespace
}  // namespace crawlerlab

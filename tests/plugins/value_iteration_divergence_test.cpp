// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Value iteration at γ = 1 on the crawler's flat surface, whose gait is a cycle
// with positive reward: the run ends with a message saying so, in both modes
// that sweep the optimal backup. Where γ = 1 has a fixed point (Sutton & Barto's
// Example 4.1: terminals, -1 a move) the same runs go on.
#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QTemporaryDir>

#include "plugin_test_support.h"
#include "sdk/runner/runner.h"
#include "sdk/world_file.h"

namespace crawlerlab {
namespace {

struct DivergenceRun {
    QString failure;
    long long steps = 0;
};

// Runs value iteration in `mode` at `gamma` on `world` until it stops or `steps` are done.
DivergenceRun runValueIteration(const QString& world, const QString& mode, double gamma, long long steps) {
    const auto registry = testing::scannedRegistry({testing::inTreePluginDir()});
    QString error;
    auto environment = registry->environmentPlugin("gridworld")->create({{"world", world}}, &error);
    EXPECT_TRUE(environment) << error.toStdString();
    auto agent = registry->agentPlugin("valueiteration")->create({{"gamma", gamma}, {"mode", mode}}, &error);
    EXPECT_TRUE(agent) << error.toStdString();
    if (!environment || !agent) return {};
    Runner runner;
    EXPECT_TRUE(runner.setup(std::move(environment), std::move(agent), {}, &error)) << error.toStdString();
    runner.run(steps);
    EXPECT_TRUE(runner.waitForIdle(60000));
    return {runner.snapshot().failure, runner.metrics().steps()};
}

const char kExpected[] = "values diverge: γ = 1 and a cycle with positive reward, so V grows without bound";

// The message names the step at which the run stopped, then says why.
bool stoppedWith(const QString& failure, const char* expected) {
    return QRegularExpression(QStringLiteral("^after step [0-9]+: ") +
                              QRegularExpression::escape(QString::fromUtf8(expected)))
        .match(failure)
        .hasMatch();
}

TEST(ValueIterationDivergence, OnlineAtGammaOneOnFlatEndsTheRunWithAMessage) {
    const DivergenceRun run = runValueIteration("preset:flat", "online", 1, 100000);
    EXPECT_TRUE(stoppedWith(run.failure, kExpected)) << run.failure.toStdString();
    EXPECT_TRUE(run.failure.endsWith("choose γ below 1")) << run.failure.toStdString();
    // Within a few hundred steps of finding the gait (the bound is 2 · 25 states · reward 1), not at step 100 000.
    EXPECT_LT(run.steps, 2000);
}

TEST(ValueIterationDivergence, PlannerAtGammaOneOnFlatEndsTheRunWithAMessage) {
    const DivergenceRun run = runValueIteration("preset:flat", "planner", 1, 100000);
    EXPECT_TRUE(stoppedWith(run.failure, kExpected)) << run.failure.toStdString();
    // The planner proves it once the greedy policy holds the gait, a cycle with reward 4 in 10 moves: it looks
    // after sweeps 1, 2, 4, ..., so within twice the sweeps that takes.
    EXPECT_LT(run.steps, 200);
}

// Every move costs 1 and nothing ends: at γ = 1 V(s) = -infinity, approached by -1 a sweep.
TEST(ValueIterationDivergence, AWorldWithoutEndAndOnlyCostsSaysTheValuesFall) {
    QTemporaryDir dir;
    World endless = World::blank(2, 2);
    for (core::Value& r : endless.rewards) r = -1;
    const QString path = dir.filePath("endless.world.json");
    QString error;
    ASSERT_TRUE(saveWorld(endless, path, &error)) << error.toStdString();
    const DivergenceRun run = runValueIteration(path, "planner", 1, 100000);
    // Proved at the first sweep: every action of every state loses 1, and nothing leaves the four states.
    EXPECT_EQ(run.failure,
              QString::fromUtf8("in the first step: values diverge: γ = 1 and a cycle with negative reward, so V "
                                "falls without bound (the last sweep changed it by up to 1); choose γ "
                                "below 1"));
}

TEST(ValueIterationDivergence, BelowGammaOneTheSameRunsGoOn) {
    for (const char* mode : {"online", "planner"}) {
        const DivergenceRun run = runValueIteration("preset:flat", mode, 0.95, 20000);
        EXPECT_TRUE(run.failure.isEmpty()) << mode << ": " << run.failure.toStdString();
        EXPECT_EQ(run.steps, 20000) << mode;
    }
}

TEST(ValueIterationDivergence, GammaOneWithAFixedPointRunsOn) {
    for (const char* mode : {"online", "planner", "evaluation"}) {
        const DivergenceRun run = runValueIteration("preset:sutton-4.1", mode, 1, 20000);
        EXPECT_TRUE(run.failure.isEmpty()) << mode << ": " << run.failure.toStdString();
        EXPECT_EQ(run.steps, 20000) << mode;
    }
}

}  // namespace
}  // namespace crawlerlab

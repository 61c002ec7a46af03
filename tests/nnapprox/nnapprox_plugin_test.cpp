// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The nnapprox plugin, loaded like any plugin, against tabular value
// iteration: the greedy policy of the trained network has the tabular cycle
// average on the paper's flat and rough surfaces, V is within 5 % of v* on
// Sutton & Barto's Figure 3.5 world, the online mode learns, and divergence
// shows as a NaN residual.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../plugins/agent_on_grid_world.h"
#include "sdk/planning.h"
#include "sdk/plugin/registry.h"
#include "sdk/world.h"

using namespace crawlerlab;
using namespace crawlerlab::core;

namespace {

class NnApproxPlugin : public crawlerlab::testing::AgentOnGridWorld {
protected:
    NnApproxPlugin() : AgentOnGridWorld("nnapprox") {}

    PlanReport tabular(Value gamma) const {
        PlannerOptions options;
        options.gamma = gamma;
        options.theta = 1e-6f;
        return planWorld(*environment->model(), options);
    }
};

// The cycle of the network's greedy policy from the start.
PolicyCycle fittedCycle(const Environment& environment, const Agent& agent) {
    const AgentSnapshot s = agent.snapshot();
    const World& world = *environment.model();
    return cycleOf(world, s.policy.data(), world.start).cycle;
}

struct Surface {
    const char* world;
    double average;
};

class CycleAverage : public NnApproxPlugin, public ::testing::WithParamInterface<Surface> {};

TEST_P(CycleAverage, GreedyPolicyOfTheNetworkMatchesTabularValueIteration) {
    for (const char* trainer : {"irprop+", "irprop-"}) {
        SCOPED_TRACE(trainer);
        start(QString::fromUtf8(GetParam().world),
              {{"mode", "fitted"}, {"gamma", 0.95}, {"trainer", trainer}, {"epochs", 50}});
        run(300);
        const PlanReport plan = tabular(0.95f);
        ASSERT_TRUE(plan.cycle.cycle.found);
        EXPECT_NEAR(plan.cycle.cycle.averageReward, GetParam().average, 1e-5);
        const PolicyCycle cycle = fittedCycle(*environment, *agent);
        ASSERT_TRUE(cycle.found);
        EXPECT_NEAR(cycle.averageReward, plan.cycle.cycle.averageReward, 1e-5) << "length " << cycle.length;
        EXPECT_TRUE(std::isfinite(agent->stepInfo().residual));
        EXPECT_LT(agent->stepInfo().residual, 0.1);
        std::printf("%s %s: cycle %d steps, average %.6f, residual %g\n", GetParam().world, trainer, cycle.length,
                    cycle.averageReward, agent->stepInfo().residual);
    }
}

INSTANTIATE_TEST_SUITE_P(PaperSurfaces, CycleAverage,
                         ::testing::Values(Surface{"preset:flat", 0.4}, Surface{"preset:rough", 4.0 / 7.0}),
                         [](const ::testing::TestParamInfo<Surface>& info) {
                             return info.index == 0 ? std::string("Flat") : std::string("Rough");
                         });

TEST_F(NnApproxPlugin, SuttonFigure35ValuesWithinFivePercentOfTheTabularOnes) {
    start("preset:sutton-3.5", {{"mode", "fitted"}, {"gamma", 0.9}, {"epochs", 50}});
    run(300);
    const PlanReport plan = tabular(0.9f);
    const AgentSnapshot s = agent->snapshot();
    ASSERT_EQ(s.values.size(), plan.values.size());
    double worst = 0;
    for (size_t i = 0; i < s.values.size(); ++i) {
        const double error = std::abs(s.values[i] - plan.values[i]) / std::max(1e-6f, std::abs(plan.values[i]));
        worst = std::max(worst, error);
        EXPECT_LE(error, 0.05) << "state " << i << ": network " << s.values[i] << ", tabular " << plan.values[i];
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
    std::printf("sutton-3.5: worst relative V error %.4f%%\n", 100 * worst);
}

TEST_F(NnApproxPlugin, OnlineModeLearnsTheRewardsAndAGoodGait) {
    start("preset:flat", {{"mode", "online"}, {"gamma", 0.95}, {"epsilon", 0.2}, {"epochs", 20}});
    run(400);
    const AgentSnapshot s = agent->snapshot();
    ASSERT_EQ(s.rewards.size(), s.values.size() * kActionCount);
    ASSERT_EQ(s.visited.size(), s.values.size());
    // Every reward it stored is the world's reward of that (state, action).
    const World& world = *environment->model();
    int learned = 0;
    for (StateId st = 0; st < world.stateCount(); ++st)
        for (int a = 0; a < kActionCount; ++a)
            if (hasAction(s.visited[st], a)) {
                EXPECT_FLOAT_EQ(s.rewards[st * kActionCount + a], world.rewards[st * kActionCount + a]);
                ++learned;
            }
    EXPECT_GT(learned, 20);
    EXPECT_FLOAT_EQ(s.epsilon, 0.2f);
    const PolicyCycle cycle = cycleOf(world, s.policy.data(), world.start).cycle;
    ASSERT_TRUE(cycle.found);
    EXPECT_GT(cycle.averageReward, 0.3);
}

TEST_F(NnApproxPlugin, DivergenceMakesTheResidualNaN) {
    // Plain gradient descent with a far too large learning rate on rewards up to 10 blows the weights up.
    start("preset:sutton-3.5", {{"trainer", "backprop"}, {"learning_rate", 10.0}, {"momentum", 0.99},
                                {"gamma", 0.99}, {"epochs", 50}});
    run(100);
    EXPECT_TRUE(std::isnan(agent->stepInfo().residual));
    EXPECT_TRUE(std::isnan(agent->snapshot().bellmanResidual));
}

TEST_F(NnApproxPlugin, ParametersAreCheckedAndHiddenLayersParsed) {
    QString error;
    EXPECT_EQ(registry->agentPlugin("nnapprox")->create({{"hidden", "16,a"}}, &error), nullptr);
    EXPECT_TRUE(error.contains("hidden")) << error.toStdString();
    EXPECT_NE(registry->agentPlugin("nnapprox")->create({{"hidden", "16x8"}}, &error), nullptr);
    EXPECT_NE(registry->agentPlugin("nnapprox")->create({{"hidden", "16,8"}}, &error), nullptr);
    EXPECT_EQ(registry->agentPlugin("nnapprox")->create({{"trainer", "rprop"}}, &error), nullptr);
    EXPECT_EQ(registry->agentPlugin("nnapprox")->create({{"gamma", 1.5}}, &error), nullptr);
    const ParameterDescriptions d = registry->agentPlugin("nnapprox")->parameters();
    QStringList keys;
    for (const ParameterDescription& p : d) keys << p.key;
    for (const char* key : {"mode", "gamma", "epsilon", "hidden", "activation", "encoding", "rbf_width", "trainer",
                            "learning_rate", "momentum", "epochs", "eta_plus", "eta_minus", "delta0", "delta_max",
                            "delta_min"})
        EXPECT_TRUE(keys.contains(QString::fromUtf8(key))) << key;
}

TEST_F(NnApproxPlugin, SameSeedSameNetwork) {
    start("preset:rough", {{"encoding", "rbf"}, {"hidden", "8,8"}, {"epochs", 5}}, 42);
    run(10);
    const std::vector<Value> first = agent->snapshot().values;
    start("preset:rough", {{"encoding", "rbf"}, {"hidden", "8,8"}, {"epochs", 5}}, 42);
    run(10);
    EXPECT_EQ(agent->snapshot().values, first);
}

}  // namespace

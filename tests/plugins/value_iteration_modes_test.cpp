// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The valueiteration plugin's planner and evaluation modes against core's
// planner (the same sweeps, so the same numbers) and against Sutton & Barto's
// published values.
#include <gtest/gtest.h>

#include <vector>

#include "core/policy_cycle.h"
#include "core/value_iteration.h"
#include "agent_on_grid_world.h"
#include "sdk/world.h"

using namespace crawlerlab;
using namespace crawlerlab::core;

namespace {

class ValueIterationModes : public crawlerlab::testing::AgentOnGridWorld {
protected:
    ValueIterationModes() : AgentOnGridWorld("valueiteration") {}

    // core's planner on the environment's model, `sweeps` sweeps (or until it stops).
    std::vector<Value> corePlanner(const PlannerOptions& options, int sweeps, Value* residual = nullptr) {
        const World& world = *environment->model();
        std::vector<Value> first(world.stateCount(), 0), second(world.stateCount(), 0);
        std::vector<uint8_t> marks(world.stateCount(), 0);
        ValueIterationPlanner planner(world.view(), options, first.data(), second.data(), marks.data());
        for (int k = 0; k < sweeps && planner.step() == StopReason::None; ++k) {
        }
        if (residual) *residual = planner.residual();
        return std::vector<Value>(planner.values(), planner.values() + world.stateCount());
    }
};

PlannerOptions optimalPlanner(Value gamma, SweepMode mode) {
    PlannerOptions options;
    options.gamma = gamma;
    options.mode = mode;
    return options;
}

}  // namespace

TEST_F(ValueIterationModes, EveryLearningStepOfThePlannerIsOneSweepOfCoresPlanner) {
    for (const char* sweep : {"sync", "inplace"}) {
        SCOPED_TRACE(sweep);
        start("preset:flat", {{"mode", "planner"}, {"gamma", 0.95}, {"sweep", sweep}});
        const SweepMode mode = QString(sweep) == "inplace" ? SweepMode::InPlace : SweepMode::Synchronous;
        for (int k = 1; k <= 3; ++k) {
            run(1);
            Value residual = 0;
            EXPECT_EQ(agent->snapshot().values, corePlanner(optimalPlanner(0.95f, mode), k, &residual)) << k;
            EXPECT_EQ(agent->stepInfo().residual, residual) << k;
            EXPECT_EQ(agent->snapshot().steps, k);
        }
    }
}

TEST_F(ValueIterationModes, PlannerOnTheFlatSurfaceAtGamma095ReachesCoresValuesAndTheTenStepGait) {
    start("preset:flat", {{"mode", "planner"}, {"gamma", 0.95}});
    run(2000);
    // core's planner stops long before 2000 sweeps; the plugin's planner stops sweeping with it.
    EXPECT_EQ(agent->snapshot().values, corePlanner(optimalPlanner(0.95f, SweepMode::Synchronous), 2000));
    const AgentSnapshot snapshot = agent->snapshot();
    EXPECT_LT(snapshot.bellmanResidual, 1e-4f);

    const World& world = *environment->model();
    std::vector<StateId> next(world.stateCount() * kActionCount);
    std::vector<Value> reward(next.size());
    buildDeterministicModel(world.view(), next.data(), reward.data());
    const DeterministicModel truth{world.stateCount(), next.data(), reward.data()};
    const PolicyCycle cycle = findPolicyCycle(truth, snapshot.policy.data(), world.start);
    ASSERT_TRUE(cycle.found);
    // The paper's Figure 9 gait, 10 steps at average reward 0.4.
    EXPECT_EQ(cycle.length, 10);
    EXPECT_NEAR(cycle.averageReward, 0.4f, 1e-6f);
}

TEST_F(ValueIterationModes, PlannerActsGreedilyOnItsValuesAndItsSnapshotKeepsTheTies) {
    start("preset:sutton-3.5", {{"mode", "planner"}, {"gamma", 0.9}, {"sweep", "inplace"}});
    run(500);
    const AgentSnapshot snapshot = agent->snapshot();
    const World& world = *environment->model();
    for (StateId s = 0; s < world.stateCount(); ++s) {
        EXPECT_EQ(snapshot.policy[s], greedyActions(world.view(), snapshot.values.data(), 0.9f, s)) << s;
        for (int draw = 0; draw < 8; ++draw) EXPECT_TRUE(hasAction(snapshot.policy[s], agent->act(s))) << s;
    }
    // Sutton & Barto (2018), Figure 3.5: V*(A) = 24.4.
    EXPECT_NEAR(snapshot.values[world.stateAt(0, 1)], 24.4, 0.05);
}

TEST_F(ValueIterationModes, EvaluationOfTheRandomPolicyGivesSuttonsFigure32) {
    start("preset:sutton-3.5", {{"mode", "evaluation"}, {"gamma", 0.9}, {"theta", 1e-5}});
    run(1000);
    const AgentSnapshot snapshot = agent->snapshot();
    const World& world = *environment->model();
    // Sutton & Barto (2018), Figure 3.2, top row.
    const double expected[] = {3.3, 8.8, 4.4, 5.3, 1.5};
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(snapshot.values[world.stateAt(0, c)], expected[c], 0.05) << c;
    // The evaluated policy is the random policy itself: every available action.
    for (StateId s = 0; s < world.stateCount(); ++s)
        EXPECT_EQ(snapshot.policy[s], environment->availableActions(s)) << s;
    EXPECT_EQ(agent->stepInfo().epsilon, 1);
}

TEST_F(ValueIterationModes, EvaluationActsUniformlyAmongTheAvailableActions) {
    start("preset:sutton-3.5", {{"mode", "evaluation"}, {"gamma", 0.9}});
    const StateId s = environment->model()->stateAt(2, 2);
    int counts[kActionCount] = {};
    for (int draw = 0; draw < 4000; ++draw) ++counts[agent->act(s)];
    // Binomial(4000, 1/4): mean 1000, standard deviation 27; 5 sigma either side.
    for (int a = 0; a < kActionCount; ++a) EXPECT_NEAR(counts[a], 1000, 137) << actionName(a);
}

TEST_F(ValueIterationModes, TheSameSeedGivesTheSameActionsInThePlanner) {
    std::vector<int> first, second;
    for (std::vector<int>* actions : {&first, &second}) {
        start("preset:flat", {{"mode", "planner"}, {"gamma", 0.95}}, 5);
        for (int t = 0; t < 50; ++t) {
            actions->push_back(agent->act(state));
            const StepResult r = environment->step(state, actions->back());
            agent->learn({state, actions->back(), r.reward, r.next, r.terminal});
            state = r.next;
        }
    }
    EXPECT_EQ(first, second);
}

TEST_F(ValueIterationModes, AnUnknownModeIsAnErrorOfCreate) {
    QString error;
    EXPECT_EQ(registry->agentPlugin("valueiteration")->create({{"mode", "policy-iteration"}}, &error), nullptr);
    EXPECT_EQ(error, "parameter 'mode': 'policy-iteration' is not one of online, planner, evaluation");
}

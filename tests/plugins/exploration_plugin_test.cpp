// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The exploration rules as plugin parameters: the valueiteration plugin with the best rule's
// parameters reproduces core's figures in docs/performance.md seed for seed, the defaults are the old
// epsilon-greedy, and the qlearning plugin maps its parameters onto the same core options.
#include <gtest/gtest.h>

#include <vector>

#include "bench/exploration_setups.h"
#include "core/policy_cycle.h"
#include "plugin_test_support.h"
#include "sdk/world.h"

using namespace crawlerlab;
using namespace crawlerlab::core;
using crawlerlab::testing::inTreePluginDir;
using crawlerlab::testing::scannedRegistry;

namespace {

// The best rule of docs/performance.md as --set would give it (its c 2 and rho 0.1 are the defaults).
ParameterSet bestRuleParameters() {
    return {{"gamma", 0.95}, {"exploration", "scale-free-counter"}, {"tie_break", "repeat-last"}};
}

// The first-ties counter rule in reward units, the best before the scale-free one.
ParameterSet counterFirstTiesParameters() {
    return {{"gamma", 0.95},       {"exploration", "counter"}, {"counter_bonus", 3.0},
            {"initial_reward", 0.3}, {"tie_break", "first"}};
}

struct PluginRun {
    std::unique_ptr<Environment> environment;
    std::unique_ptr<Agent> agent;
};

PluginRun start(PluginRegistry& registry, const QString& world, const QString& agentId, const ParameterSet& p,
                uint32_t seed) {
    PluginRun run;
    QString error;
    run.environment = registry.environmentPlugin("gridworld")->create({{"world", world}}, &error);
    EXPECT_NE(run.environment, nullptr) << error.toStdString();
    run.agent = registry.agentPlugin(agentId)->create(p, &error);
    EXPECT_NE(run.agent, nullptr) << error.toStdString();
    if (!run.environment || !run.agent) return {};
    run.agent->seed(seed);
    run.environment->seed(seed);
    EXPECT_TRUE(run.agent->reset(EnvironmentInfo::of(*run.environment), &error)) << error.toStdString();
    return run;
}

// Steps until the plugin's greedy policy (its snapshot, first tied action) follows the optimal gait's cycle
// through the environment's true model: what core's onlineStepsToGait() counts; -1 if not within the window.
int pluginStepsToGait(PluginRegistry& registry, const QString& world, Value optimalAverage, const ParameterSet& p,
                      uint32_t seed) {
    PluginRun run = start(registry, world, "valueiteration", p, seed);
    if (!run.agent) return -2;
    const crawlerlab::bench::TrueModel truth(run.environment->model()->view());
    StateId s = run.environment->reset();
    for (int t = 1; t <= crawlerlab::bench::kSampleEfficiencyWindow; ++t) {
        const int a = run.agent->act(s);
        const StepResult r = run.environment->step(s, a);
        run.agent->learn({s, a, r.reward, r.next, r.terminal});
        s = r.next;
        const AgentSnapshot snapshot = run.agent->snapshot();
        const PolicyCycle cycle = findPolicyCycle(truth.model, snapshot.policy.data(), run.environment->model()->view().start);
        if (crawlerlab::bench::reachesGait(cycle, optimalAverage)) return t;
    }
    return -1;
}

std::vector<int> pluginActions(PluginRegistry& registry, const QString& agentId, const ParameterSet& p, uint32_t seed,
                               int steps) {
    PluginRun run = start(registry, "preset:rough", agentId, p, seed);
    std::vector<int> actions;
    if (!run.agent) return actions;
    StateId s = run.environment->reset();
    for (int t = 0; t < steps; ++t) {
        const int a = run.agent->act(s);
        actions.push_back(a);
        const StepResult r = run.environment->step(s, a);
        run.agent->learn({s, a, r.reward, r.next, r.terminal});
        s = r.next;
    }
    return actions;
}

}  // namespace

TEST(ExplorationPlugins, BestRuleReproducesTheCoreFigures) {
    std::unique_ptr<PluginRegistry> registry = scannedRegistry({inTreePluginDir()});
    ASSERT_NE(registry->agentPlugin("valueiteration"), nullptr);
    namespace lab = crawlerlab::bench;
    const lab::GaitProblem& flat = *lab::gaitProblems().flat;
    const lab::GaitProblem& rough = *lab::gaitProblems().rough;
    const ParameterSet best = bestRuleParameters();
    for (uint32_t seed : {1u, 2u, 3u, 50u}) {
        const int f = pluginStepsToGait(*registry, "preset:flat", flat.optimalAverage, best, seed);
        const int r = pluginStepsToGait(*registry, "preset:rough", rough.optimalAverage, best, seed);
        EXPECT_EQ(f, lab::onlineStepsToGait(flat, lab::bestOnlineRule(), seed)) << "seed " << seed;
        EXPECT_EQ(r, lab::onlineStepsToGait(rough, lab::bestOnlineRule(), seed)) << "seed " << seed;
        EXPECT_GT(f, 0);
        EXPECT_LE(f, 100);
        EXPECT_LE(r, 100);
    }
    const ParameterSet firstTies = counterFirstTiesParameters();
    for (uint32_t seed : {1u, 50u})
        EXPECT_EQ(pluginStepsToGait(*registry, "preset:flat", flat.optimalAverage, firstTies, seed),
                  lab::onlineStepsToGait(flat, lab::counterFirstTiesRule(), seed))
            << "seed " << seed;
    // The counter rule with random ties draws random numbers, so this compares runs that differ by seed.
    ParameterSet randomTies = firstTies;
    randomTies["counter_bonus"] = 2.5;
    randomTies["initial_reward"] = 0.2;
    randomTies["tie_break"] = "random";
    for (uint32_t seed : {1u, 2u, 3u, 50u})
        EXPECT_EQ(pluginStepsToGait(*registry, "preset:flat", flat.optimalAverage, randomTies, seed),
                  lab::onlineStepsToGait(flat, lab::counterRandomTiesRule(), seed))
            << "seed " << seed;
}

TEST(ExplorationPlugins, DefaultsAreTheOldEpsilonGreedy) {
    std::unique_ptr<PluginRegistry> registry = scannedRegistry({inTreePluginDir()});
    const ParameterSet explicitDefaults = {{"exploration", "epsilon-greedy"}, {"tie_break", "random"},
                                           {"epsilon_decay", 1.0},           {"epsilon_min", 0.0},
                                           {"initial_reward", 0.0}};
    for (uint32_t seed : {1u, 9u}) {
        const std::vector<int> plugin = pluginActions(*registry, "valueiteration", {}, seed, 300);
        EXPECT_EQ(plugin, pluginActions(*registry, "valueiteration", explicitDefaults, seed, 300));
        // core's Algorithm 1 with its default options (epsilon 0.1, gamma 0.9) on the same world and seed.
        PluginRun run = start(*registry, "preset:rough", "valueiteration", {}, seed);
        ASSERT_NE(run.environment, nullptr);
        const crawlerlab::bench::TrueModel truth(run.environment->model()->view());
        const StateId n = truth.model.states;
        std::vector<Value> rewards(n * kActionCount), values(n);
        std::vector<ActionMask> visited(n);
        OnlineValueIteration agent(n, truth.next.data(), rewards.data(), values.data(), visited.data());
        Rng rng(seed);
        StateId s = run.environment->model()->view().start;
        for (int t = 0; t < 300; ++t) {
            const int a = agent.act(s, rng);
            ASSERT_EQ(a, plugin[t]) << "seed " << seed << ", step " << t;
            agent.learn(s, a, truth.reward[s * kActionCount + a]);
            s = truth.next[s * kActionCount + a];
        }
    }
}

TEST(ExplorationPlugins, QLearningMapsTheRuleOntoCore) {
    std::unique_ptr<PluginRegistry> registry = scannedRegistry({inTreePluginDir()});
    const ParameterSet p = {{"exploration", "vdbe"},   {"vdbe_sigma", 0.5}, {"initial_value", 2.0},
                            {"epsilon_decay", 0.99}, {"epsilon_min", 0.05}, {"tie_break", "first"}};
    const uint32_t seed = 4;
    const std::vector<int> plugin = pluginActions(*registry, "qlearning", p, seed, 300);
    QLearningOptions o;  // the plugin's defaults: alpha 0.5, gamma 0.9, epsilon 0.1
    o.epsilon = {0.1f, 0.05f, DecayKind::Exponential, 0.99f, 0};
    o.exploration.rule = ExplorationRule::Vdbe;
    o.exploration.vdbeSigma = 0.5f;
    o.exploration.tieBreak = TieBreak::FirstInOrder;
    o.initialValue = 2.0f;
    PluginRun run = start(*registry, "preset:rough", "qlearning", {}, seed);
    ASSERT_NE(run.environment, nullptr);
    const crawlerlab::bench::TrueModel truth(run.environment->model()->view());
    const StateId n = truth.model.states;
    std::vector<Value> q(n * kActionCount), epsilons(n);
    std::vector<ActionMask> visited(n);
    std::vector<uint16_t> counts(n * kActionCount);
    QLearning agent(n, q.data(), visited.data());
    agent.setOptions(o);
    agent.setExplorationStorage({counts.data(), epsilons.data()});
    agent.reset();
    Rng rng(seed);
    StateId s = run.environment->model()->view().start;
    for (int t = 0; t < 300; ++t) {
        const int a = agent.act(s, modelActions(truth.model, s), rng);
        ASSERT_EQ(a, plugin[t]) << "step " << t;
        const StateId to = truth.next[s * kActionCount + a];
        agent.learn(s, a, truth.reward[s * kActionCount + a], to, modelActions(truth.model, to), false, rng);
        s = to;
    }
}

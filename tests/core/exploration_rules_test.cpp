// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bench/exploration_setups.h"
#include "core/exploration.h"
#include "core/online_value_iteration.h"
#include "core/q_learning.h"
#include "test_worlds.h"

using namespace crawlerlab::core;
using crawlerlab::testing::makeFlat;
using crawlerlab::testing::makeWorld;

TEST(Softmax, ProbabilitiesAreTheClosedForm) {
    const Value q[4] = {1.0f, 2.0f, 0.0f, 3.0f};
    const ActionMask all = 0xF;
    Value p[4];
    ASSERT_TRUE(softmaxProbabilities(q, all, 0.5f, p));
    double z = 0;
    for (int a = 0; a < 4; ++a) z += std::exp(q[a] / 0.5);
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(p[a], std::exp(q[a] / 0.5) / z, 1e-6) << actionName(a);
    // Only the available actions share the mass.
    ASSERT_TRUE(softmaxProbabilities(q, actionBit(Up) | actionBit(Left), 1.0f, p));
    EXPECT_NEAR(p[Up], std::exp(1.0) / (std::exp(1.0) + 1), 1e-6);
    EXPECT_NEAR(p[Left], 1 / (std::exp(1.0) + 1), 1e-6);
    EXPECT_EQ(p[Down], 0);
    EXPECT_EQ(p[Right], 0);
    EXPECT_FALSE(softmaxProbabilities(q, 0, 1.0f, p));
}

TEST(Softmax, LargeValuesDoNotOverflow) {
    // exp(1000 / 0.1) is inf in float; subtracting the max keeps the closed form.
    const Value q[4] = {1000.0f, 999.9f, 0, 0};
    Value p[4];
    ASSERT_TRUE(softmaxProbabilities(q, actionBit(Up) | actionBit(Down), 0.1f, p));
    const double d = (static_cast<double>(q[Down]) - q[Up]) / 0.1;  // about -1 (999.9f is not exactly 999.9)
    EXPECT_NEAR(p[Up], 1 / (1 + std::exp(d)), 1e-5);
    EXPECT_NEAR(p[Down], std::exp(d) / (1 + std::exp(d)), 1e-5);
}

TEST(Softmax, ZeroTemperatureIsGreedyWithTiesShared) {
    const Value q[4] = {2, 1, 2, 0};
    Value p[4];
    ASSERT_TRUE(softmaxProbabilities(q, 0xF, 0, p));
    EXPECT_FLOAT_EQ(p[Up], 0.5f);
    EXPECT_FLOAT_EQ(p[Left], 0.5f);
    EXPECT_EQ(p[Down] + p[Right], 0);
}

TEST(Softmax, SampleFrequenciesMatchTheProbabilities) {
    const Value q[4] = {0.5f, -1.0f, 1.5f, 0.0f};
    Value p[4];
    softmaxProbabilities(q, 0xF, 0.8f, p);
    Rng rng(21);
    const int draws = 40000;
    int counts[4] = {0, 0, 0, 0};
    for (int i = 0; i < draws; ++i) ++counts[softmaxAction(q, 0xF, 0.8f, rng)];
    for (int a = 0; a < 4; ++a) {
        const double sd = std::sqrt(draws * p[a] * (1 - p[a]));
        EXPECT_NEAR(counts[a], draws * p[a], 4 * sd) << actionName(a);  // 4 standard deviations
    }
}

TEST(Softmax, TemperatureDecaysWithItsOwnSchedule) {
    ExplorationOptions o;
    o.temperature = {2.0f, 0.5f, DecayKind::Exponential, 0.5f, 0};
    EXPECT_FLOAT_EQ(o.temperature.at(0), 2.0f);
    EXPECT_FLOAT_EQ(o.temperature.at(1), 1.0f);
    EXPECT_FLOAT_EQ(o.temperature.at(10), 0.5f);
}

TEST(Vdbe, EpsilonUpdateMatchesAHandComputation) {
    // sigma 1, value difference 0.5, 4 actions (delta 1/4), epsilon 1:
    //   e^-0.5 = 0.60653066, f = (1 - 0.60653066) / (1 + 0.60653066) = 0.24491866,
    //   epsilon' = 0.25 * 0.24491866 + 0.75 * 1 = 0.81122967.
    const Value e1 = vdbeEpsilonUpdate(1.0f, 0.5f, 1.0f, 4);
    EXPECT_NEAR(e1, 0.81122967f, 1e-6f);
    // The sign of the difference does not matter.
    EXPECT_FLOAT_EQ(vdbeEpsilonUpdate(1.0f, -0.5f, 1.0f, 4), e1);
    // No change, 3 actions: f = 0, epsilon' = 2/3 * 0.81122967 = 0.54081978.
    EXPECT_NEAR(vdbeEpsilonUpdate(e1, 0, 1.0f, 3), 0.54081978f, 1e-6f);
    // sigma 2, difference 3, 2 actions, epsilon 0.2: e^-1.5 = 0.22313016,
    //   f = 0.77686984 / 1.22313016 = 0.63514895, epsilon' = 0.5 * 0.63514895 + 0.5 * 0.2 = 0.41757448.
    EXPECT_NEAR(vdbeEpsilonUpdate(0.2f, 3.0f, 2.0f, 2), 0.41757448f, 1e-6f);
    EXPECT_FLOAT_EQ(vdbeEpsilonUpdate(0.3f, 3.0f, 2.0f, 0), 0.3f) << "no actions: unchanged";
}

TEST(Vdbe, OnlineAgentUsesTheValueChangeOfTheLearnedState) {
    auto w = makeWorld({"S.."});
    std::vector<StateId> next(3 * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size()), values(3), eps(3);
    std::vector<ActionMask> visited(3);
    buildDeterministicModel(w.world, next.data(), truth.data());
    OnlineValueIteration agent(3, next.data(), rewards.data(), values.data(), visited.data());
    OnlineValueIterationOptions o;
    o.gamma = 0.5f;
    o.exploration.rule = ExplorationRule::Vdbe;
    o.exploration.vdbeSigma = 1.0f;
    agent.setOptions(o);
    agent.setExplorationStorage({nullptr, eps.data()});
    EXPECT_FLOAT_EQ(eps[0], 1.0f) << "Tokic's epsilon(s) starts at 1";
    agent.learn(0, Right, 4);
    // V(0) goes 0 -> 4 in the sweep; state 0 has one action (delta 1):
    //   epsilon(0) = f = (1 - e^-4) / (1 + e^-4) = 0.98168436 / 1.01831564 = 0.96402758.
    EXPECT_NEAR(eps[0], 0.96402758f, 1e-6f);
    EXPECT_FLOAT_EQ(eps[1], 1.0f) << "only the state learned in is updated";
    EXPECT_FLOAT_EQ(agent.explorer().stateEpsilon(0, 0), eps[0]);
}

TEST(Vdbe, QLearningUsesAlphaTimesTheTdError) {
    std::vector<Value> q(2 * kActionCount), eps(2);
    std::vector<ActionMask> visited(2);
    QLearning agent(2, q.data(), visited.data());
    QLearningOptions o;
    o.alpha = 0.5f;
    o.exploration.rule = ExplorationRule::Vdbe;
    agent.setOptions(o);
    agent.setExplorationStorage({nullptr, eps.data()});
    Rng rng(1);
    const ActionMask two = actionBit(Down) | actionBit(Right);
    const int a = agent.act(0, two, rng);
    agent.learn(0, a, 1.0f, 1, 0, true, rng);
    // TD error 1, value difference 0.5 * 1, |A(0)| = 2:
    //   epsilon(0) = 0.5 * 0.24491866 + 0.5 * 1 = 0.62245933.
    EXPECT_NEAR(eps[0], 0.62245933f, 1e-6f);
}

TEST(Counter, CountsEveryLearnedAction) {
    auto w = makeFlat();
    const StateId n = stateCount(w.world);
    std::vector<StateId> next(n * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size()), values(n);
    std::vector<ActionMask> visited(n);
    std::vector<uint16_t> counts(next.size(), 7);
    buildDeterministicModel(w.world, next.data(), truth.data());
    OnlineValueIteration agent(n, next.data(), rewards.data(), values.data(), visited.data());
    agent.setExplorationStorage({counts.data(), nullptr});
    EXPECT_EQ(counts[0], 0) << "attaching resets the counts";
    agent.learn(0, Down, 0);
    agent.learn(0, Down, 0);
    agent.learn(5, Right, 0);
    EXPECT_EQ(agent.explorer().count(0, Down), 2);
    EXPECT_EQ(agent.explorer().count(5, Right), 1);
    EXPECT_EQ(agent.explorer().count(0, Right), 0);
    int total = 0;
    for (uint16_t c : counts) total += c;
    EXPECT_EQ(total, 3);
    agent.reset();
    EXPECT_EQ(agent.explorer().count(0, Down), 0);

    std::vector<Value> qTable(n * kActionCount);
    std::vector<ActionMask> qVisited(n);
    QLearning learner(n, qTable.data(), qVisited.data());
    learner.setExplorationStorage({counts.data(), nullptr});
    Rng rng(2);
    learner.learn(3, Left, 0, 2, 0xF, false, rng);
    EXPECT_EQ(learner.explorer().count(3, Left), 1);
}

TEST(Counter, CountsSaturate) {
    uint16_t counts[kActionCount] = {0, 0, 0, 0};
    Explorer e;
    ExplorationOptions o;
    e.attach(1, {counts, nullptr}, o);
    counts[Up] = 0xFFFE;
    e.observe(o, 0, Up, 0xF, 0);
    e.observe(o, 0, Up, 0xF, 0);
    EXPECT_EQ(counts[Up], 0xFFFF);
}

TEST(Counter, PrefersTheLeastTriedActionAmongEqualValues) {
    const Value q[4] = {1, 1, 1, 1};
    const uint16_t counts[4] = {3, 0, 1, 5};
    Rng rng(5);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(counterAction(q, 0xF, counts, 1.0f, rng), Down);
    // The bonus trades off against the value: c / sqrt(1 + n) is 1 for n = 0, 0.5 for n = 3.
    const Value q2[4] = {1.6f, 1.0f, 0, 0};
    EXPECT_EQ(counterAction(q2, actionBit(Up) | actionBit(Down), counts, 1.0f, rng), Up);  // 2.1 > 2.0
    const Value q3[4] = {1.4f, 1.0f, 0, 0};
    EXPECT_EQ(counterAction(q3, actionBit(Up) | actionBit(Down), counts, 1.0f, rng), Down);  // 1.9 < 2.0
    EXPECT_EQ(counterAction(q, 0, counts, 1.0f, rng), -1);
}

TEST(OptimisticInitialReward, UnvisitedPairsStartAtTheInitialReward) {
    auto w = makeWorld({"S.."});
    std::vector<StateId> next(3 * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size()), values(3);
    std::vector<ActionMask> visited(3);
    buildDeterministicModel(w.world, next.data(), truth.data());
    OnlineValueIteration agent(3, next.data(), rewards.data(), values.data(), visited.data());
    OnlineValueIterationOptions o;
    o.initialReward = 5;
    agent.setOptions(o);
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Right], 5) << "setOptions writes the unvisited pairs";
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Left], 0) << "an action that does not exist stays 0";
    agent.learn(0, Right, -1);
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Right], -1);
    // Drawn to the untried pair: from state 1, left (known 0 reward into state 0) loses to right (5).
    Rng rng(3);
    o.epsilon.start = 0;
    agent.setOptions(o);
    EXPECT_EQ(agent.act(1, rng), Right);
    agent.reset();
    EXPECT_FLOAT_EQ(rewards[0 * kActionCount + Right], 5);
    EXPECT_FLOAT_EQ(rewards[2 * kActionCount + Left], 5);
}

namespace {
// The first `steps` actions of the online agent on flat with `options`, seeded.
std::vector<int> onlineActions(const OnlineValueIterationOptions& options, uint32_t seed, int steps = 200,
                               bool storage = true) {
    auto w = makeFlat(2);
    const StateId n = stateCount(w.world);
    std::vector<StateId> next(n * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size()), values(n), eps(n);
    std::vector<ActionMask> visited(n);
    std::vector<uint16_t> counts(next.size());
    buildDeterministicModel(w.world, next.data(), truth.data());
    OnlineValueIteration agent(n, next.data(), rewards.data(), values.data(), visited.data());
    agent.setOptions(options);
    if (storage) agent.setExplorationStorage({counts.data(), eps.data()});
    Rng rng(seed);
    std::vector<int> actions;
    StateId s = w.world.start;
    for (int t = 0; t < steps; ++t) {
        const int a = agent.act(s, rng);
        actions.push_back(a);
        agent.learn(s, a, truth[s * kActionCount + a]);
        s = next[s * kActionCount + a];
    }
    return actions;
}

std::vector<int> qActions(const QLearningOptions& options, uint32_t seed, int steps = 200) {
    auto w = makeFlat(2);
    const StateId n = stateCount(w.world);
    std::vector<StateId> next(n * kActionCount);
    std::vector<Value> truth(next.size()), q(next.size()), eps(n);
    std::vector<ActionMask> visited(n);
    std::vector<uint16_t> counts(next.size());
    buildDeterministicModel(w.world, next.data(), truth.data());
    const DeterministicModel m = {n, next.data(), truth.data()};
    QLearning agent(n, q.data(), visited.data());
    agent.setOptions(options);
    agent.setExplorationStorage({counts.data(), eps.data()});
    agent.reset();
    Rng rng(seed);
    std::vector<int> actions;
    StateId s = w.world.start;
    for (int t = 0; t < steps; ++t) {
        const int a = agent.act(s, modelActions(m, s), rng);
        actions.push_back(a);
        const StateId to = next[s * kActionCount + a];
        agent.learn(s, a, truth[s * kActionCount + a], to, modelActions(m, to), false, rng);
        s = to;
    }
    return actions;
}

std::vector<ExplorationOptions> everyRule() {
    std::vector<ExplorationOptions> rules(4);
    rules[0].rule = ExplorationRule::EpsilonGreedy;
    rules[1].rule = ExplorationRule::Softmax;
    rules[2].rule = ExplorationRule::Counter;
    rules[3].rule = ExplorationRule::Vdbe;
    return rules;
}
}  // namespace

TEST(Exploration, EveryRuleIsReproducibleForASeed) {
    for (const ExplorationOptions& rule : everyRule()) {
        OnlineValueIterationOptions o;
        o.gamma = 0.95f;
        o.exploration = rule;
        o.initialReward = rule.rule == ExplorationRule::Counter ? 0.2f : 0.0f;
        const int r = static_cast<int>(rule.rule);
        EXPECT_EQ(onlineActions(o, 7), onlineActions(o, 7)) << "online, rule " << r;
        if (rule.rule != ExplorationRule::Counter) {  // counter on flat draws only for ties, which can coincide
            EXPECT_NE(onlineActions(o, 7), onlineActions(o, 8)) << "online, rule " << r;
        }
        QLearningOptions qo;
        qo.exploration = rule;
        qo.sarsa = rule.rule == ExplorationRule::Softmax;  // SARSA's pending action goes through the rule too
        EXPECT_EQ(qActions(qo, 7), qActions(qo, 7)) << "Q-learning, rule " << r;
        EXPECT_NE(qActions(qo, 7), qActions(qo, 8)) << "Q-learning, rule " << r;
    }
}

TEST(Exploration, DefaultRuleIsTheOldEpsilonGreedy) {
    // Today's behaviour for a seed: the default options, with or without exploration storage, choose exactly
    // what epsilonGreedyAction() on r(s,a) + gamma V(delta(s,a)) chooses.
    OnlineValueIterationOptions o;
    o.gamma = 0.95f;
    o.epsilon.start = 0.1f;
    const std::vector<int> withStorage = onlineActions(o, 3, 300, true);
    EXPECT_EQ(withStorage, onlineActions(o, 3, 300, false));

    auto w = makeFlat(2);
    const StateId n = stateCount(w.world);
    std::vector<StateId> next(n * kActionCount);
    std::vector<Value> truth(next.size()), rewards(next.size(), 0), values(n, 0);
    buildDeterministicModel(w.world, next.data(), truth.data());
    const DeterministicModel belief = {n, next.data(), rewards.data()};
    Rng rng(3);
    StateId s = w.world.start;
    for (int t = 0; t < 300; ++t) {
        Value q[kActionCount];
        const ActionMask available = modelActionValues(belief, values.data(), o.gamma, s, q);
        const int a = epsilonGreedyAction(q, available, 0.1f, rng);
        ASSERT_EQ(a, withStorage[t]) << "step " << t;
        rewards[s * kActionCount + a] = truth[s * kActionCount + a];
        sweepModel(belief, o.gamma, values.data(), values.data());
        s = next[s * kActionCount + a];
    }
}

TEST(SampleEfficiency, CounterRuleWithFirstTiesIsTheSameRunForEverySeed) {
    // Why the first-ties counter rule's figures are one run, not a sample (docs/performance.md): with
    // first-in-order ties the counter rule never draws a random number, so the seed cannot change what it does.
    using namespace crawlerlab::bench;
    const OnlineValueIterationOptions rule = counterFirstTiesRule();
    for (const GaitProblem* world : {gaitProblems().flat.get(), gaitProblems().rough.get()}) {
        const int first = onlineStepsToGait(*world, rule, 1);
        for (uint32_t seed : {2u, 17u, 101u, 4000000000u})
            EXPECT_EQ(onlineStepsToGait(*world, rule, seed), first) << world->name << ", seed " << seed;
    }
}

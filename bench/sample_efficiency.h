// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Sample efficiency of the exploration rules: how many learning
// steps the online value-iteration agent (Algorithm 1) or Q-learning needs
// until the greedy policy's cycle from the start, followed through the true
// world, first pays the optimal average reward. Shared by
// bench/sample_efficiency_bench.cpp, which prints the table in docs/performance.md, and the GoogleTests that guard
// its claims.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/crawler_kinematics.h"
#include "core/online_value_iteration.h"
#include "core/policy_cycle.h"
#include "core/q_learning.h"
#include "core/value_iteration.h"
#include "bench/owned_world.h"

namespace crawlerlab::bench {

/** Steps in which a run counts as having found the gait for the "within" share. */
constexpr int kSampleEfficiencyWindow = 1000;

/** The paper's two surfaces at gamma 0.95 and their optimal gaits (average reward of the cycle). */
struct GaitWorld {
    const char* name;
    core::Value lowRowScale;  ///< makeFlat(1) is flat, makeFlat(2) is rough
    core::Value optimalAverage;
};
inline const GaitWorld kFlatGait = {"flat", 1.0f, 0.4f};
inline const GaitWorld kRoughGait = {"rough", 2.0f, 4.0f / 7.0f};
constexpr core::Value kGaitGamma = 0.95f;

/** The true model of a world: delta and r, as buildDeterministicModel() gives them. */
struct TrueModel {
    std::vector<core::StateId> next;
    std::vector<core::Value> reward;
    core::DeterministicModel model;
    explicit TrueModel(const core::GridWorld& w) : next(core::stateCount(w) * core::kActionCount), reward(next.size()) {
        core::buildDeterministicModel(w, next.data(), reward.data());
        model = {core::stateCount(w), next.data(), reward.data()};
    }
};

inline bool reachesGait(const core::PolicyCycle& c, core::Value target) {
    return c.found && c.averageReward >= target - 1e-4f;
}

/**
 * The CS188 crawler preset (core::cs188Crawler()) as a gait problem: the world is crawlerGridWorld() over the
 * expected rewards of tabulateCrawlerRewards() (the preset's exact encoder and carpet make every move's reward
 * exactly its expectation, so learning from the table is learning from the crawler). gamma 0.9, CS188's and
 * the crawler race's; the optimal average is the one of the cycle that core's planner's greedy policy, solved
 * to theta 1e-6, reaches from the start.
 */
struct CrawlerGait {
    const char* name;
    core::Value gamma;
    std::vector<core::Value> rewards;
    core::GridWorld world;
    core::Value optimalAverage;
};
constexpr core::Value kCs188Gamma = 0.9f;

inline const CrawlerGait& cs188Gait() {
    static const CrawlerGait gait = [] {
        const core::CrawlerConfig config = core::cs188Crawler();
        CrawlerGait g{"CS188 crawler", kCs188Gamma, std::vector<core::Value>(core::stateCount(config) * core::kActionCount),
                      {}, 0};
        core::tabulateCrawlerRewards(config, g.rewards.data());
        g.world = core::crawlerGridWorld(config, g.rewards.data());
        const core::StateId n = core::stateCount(g.world);
        std::vector<core::Value> first(n, 0), second(n, 0);
        core::PlannerOptions options;
        options.gamma = g.gamma;
        options.theta = 1e-6f;
        core::ValueIterationPlanner planner(g.world, options, first.data(), second.data(), nullptr);  // γ < 1
        planner.run();
        std::vector<core::StateId> next(n * core::kActionCount);
        std::vector<core::Value> reward(next.size());
        core::buildDeterministicModel(g.world, next.data(), reward.data());
        const core::DeterministicModel truth = {n, next.data(), reward.data()};
        std::vector<core::ActionMask> policy(n);
        g.optimalAverage =
            core::greedyCycleIn(truth, planner.values(), g.gamma, truth, g.world.start, policy.data()).averageReward;
        return g;
    }();
    return gait;
}

/**
 * Steps of the online agent with `options` on `world` until the greedy cycle of its belief, with the true
 * rewards, first reaches `optimalAverage`; -1 if not within `limit`. The gait is checked after every learn().
 */
inline int onlineStepsToGaitIn(const core::GridWorld& world, core::Value optimalAverage,
                               const core::OnlineValueIterationOptions& options, uint32_t seed,
                               int limit = kSampleEfficiencyWindow) {
    const TrueModel truth(world);
    const core::StateId n = core::stateCount(world);
    std::vector<core::Value> rewards(n * core::kActionCount), values(n), epsilons(n);
    std::vector<core::ActionMask> visited(n), policy(n);
    std::vector<uint16_t> counts(n * core::kActionCount);
    core::OnlineValueIteration agent(n, truth.next.data(), rewards.data(), values.data(), visited.data());
    agent.setOptions(options);
    agent.setExplorationStorage({counts.data(), epsilons.data()});
    agent.reset();
    core::Rng rng(seed);
    core::StateId s = world.start;
    for (int t = 1; t <= limit; ++t) {
        const int a = agent.act(s, rng);
        const core::StateId i = s * core::kActionCount + a;
        agent.learn(s, a, truth.reward[i]);
        s = truth.next[i];
        const core::PolicyCycle c = core::greedyCycleIn(agent.model(), agent.values(), options.gamma, truth.model,
                                                        world.start, policy.data());
        if (reachesGait(c, optimalAverage)) return t;
    }
    return -1;
}

/** onlineStepsToGaitIn() on the paper's `flat` or `rough`. */
inline int onlineStepsToGait(const GaitWorld& world, const core::OnlineValueIterationOptions& options, uint32_t seed,
                             int limit = kSampleEfficiencyWindow) {
    const OwnedWorld w = makeFlat(world.lowRowScale);
    return onlineStepsToGaitIn(w.world, world.optimalAverage, options, seed, limit);
}

/** onlineStepsToGaitIn() on the CS188 crawler, with `options` at the crawler's gamma. */
inline int onlineStepsToGait(const CrawlerGait& crawler, core::OnlineValueIterationOptions options, uint32_t seed,
                             int limit = kSampleEfficiencyWindow) {
    options.gamma = crawler.gamma;
    return onlineStepsToGaitIn(crawler.world, crawler.optimalAverage, options, seed, limit);
}

/**
 * The same for Q-learning: the greedy policy of Q (first tied action), its
 * cycle followed through the true model.
 */
inline int qLearningStepsToGaitIn(const core::GridWorld& world, core::Value optimalAverage,
                                  const core::QLearningOptions& options, uint32_t seed,
                                  int limit = kSampleEfficiencyWindow) {
    const TrueModel truth(world);
    const core::StateId n = core::stateCount(world);
    std::vector<core::Value> q(n * core::kActionCount), epsilons(n);
    std::vector<core::ActionMask> visited(n), policy(n), available(n);
    std::vector<uint16_t> counts(n * core::kActionCount);
    for (core::StateId s = 0; s < n; ++s) available[s] = core::modelActions(truth.model, s);
    core::QLearning agent(n, q.data(), visited.data());
    agent.setOptions(options);
    agent.setExplorationStorage({counts.data(), epsilons.data()});
    agent.reset();
    core::Rng rng(seed);
    core::StateId s = world.start;
    for (int t = 1; t <= limit; ++t) {
        const int a = agent.act(s, available[s], rng);
        const core::StateId i = s * core::kActionCount + a;
        const core::StateId next = truth.next[i];
        agent.learn(s, a, truth.reward[i], next, available[next], false, rng);
        s = next;
        for (core::StateId k = 0; k < n; ++k) policy[k] = agent.greedy(k, available[k]);
        if (reachesGait(core::findPolicyCycle(truth.model, policy.data(), world.start), optimalAverage)) return t;
    }
    return -1;
}

inline int qLearningStepsToGait(const GaitWorld& world, const core::QLearningOptions& options, uint32_t seed,
                                int limit = kSampleEfficiencyWindow) {
    const OwnedWorld w = makeFlat(world.lowRowScale);
    return qLearningStepsToGaitIn(w.world, world.optimalAverage, options, seed, limit);
}

inline int qLearningStepsToGait(const CrawlerGait& crawler, core::QLearningOptions options, uint32_t seed,
                                int limit = kSampleEfficiencyWindow) {
    options.gamma = crawler.gamma;
    return qLearningStepsToGaitIn(crawler.world, crawler.optimalAverage, options, seed, limit);
}

/** Median, 90th percentile (nearest rank) and the share within the window, over seeds; -1 = not reached. */
struct SampleEfficiency {
    double median = 0;        ///< steps; a run that never got there counts as infinitely long
    int percentile90 = 0;     ///< steps, nearest rank; -1 when more than 10 % never got there
    int worst = 0;            ///< the slowest run; -1 when one never got there
    double withinWindow = 0;  ///< share of the seeds that got there within kSampleEfficiencyWindow steps
};

inline SampleEfficiency summarise(std::vector<int> steps) {
    const int never = 1 << 30;
    for (int& s : steps)
        if (s < 0) s = never;
    std::sort(steps.begin(), steps.end());
    SampleEfficiency e;
    const size_t n = steps.size();
    const int upper = steps[n / 2], lower = n % 2 ? upper : steps[n / 2 - 1];
    e.median = upper >= never ? -1 : 0.5 * (static_cast<double>(lower) + upper);
    const size_t rank = (n * 9 + 9) / 10;  // ceil(0.9 n)
    e.percentile90 = steps[rank - 1] >= never ? -1 : steps[rank - 1];
    e.worst = steps.back() >= never ? -1 : steps.back();
    e.withinWindow = static_cast<double>(std::count_if(steps.begin(), steps.end(),
                                                       [](int s) { return s <= kSampleEfficiencyWindow; })) /
                     static_cast<double>(n);
    return e;
}

constexpr uint32_t kSampleEfficiencySeeds = 100;  ///< seeds 1..100

template <typename Run>
SampleEfficiency measureSeeds(Run run) {
    std::vector<int> steps;
    for (uint32_t seed = 1; seed <= kSampleEfficiencySeeds; ++seed) steps.push_back(run(seed));
    return summarise(steps);
}

/**
 * The online agent's rules as measured in docs/performance.md, with the
 * parameters tuned on seeds 101-200 (the table reports seeds 1-100).
 */
struct OnlineRuleSetup {
    const char* name;
    core::OnlineValueIterationOptions options;
};

inline core::OnlineValueIterationOptions gaitOptions() {
    core::OnlineValueIterationOptions o;
    o.gamma = kGaitGamma;
    return o;
}

/** The paper's setting: epsilon-greedy, epsilon 0.1 (the default rule). */
inline core::OnlineValueIterationOptions paperEpsilonGreedy() {
    core::OnlineValueIterationOptions o = gaitOptions();
    o.epsilon.start = 0.1f;
    return o;
}

/**
 * The best rule found: counter-based, c = 3, with optimistic initial rewards r0 = 0.3 and the first tied action
 * (TieBreak::FirstInOrder). With first-in-order ties the counter rule draws no random number at all: the run is
 * the same for every seed, so the seeds 101-200 it was tuned on say nothing about seeds 1-100. It was chosen as
 * the middle of the (c, r0) region in which flat and rough both stay at 60 / <= 43 steps (docs/performance.md).
 */
inline core::OnlineValueIterationOptions bestOnlineRule() {
    core::OnlineValueIterationOptions o = gaitOptions();
    o.exploration.rule = core::ExplorationRule::Counter;
    o.exploration.counterBonus = 3.0f;
    o.exploration.tieBreak = core::TieBreak::FirstInOrder;
    o.initialReward = 0.3f;
    return o;
}

/** The best rule with seeded random ties: counter-based, c = 2.5, optimistic initial rewards r0 = 0.2. */
inline core::OnlineValueIterationOptions bestRandomTieRule() {
    core::OnlineValueIterationOptions o = gaitOptions();
    o.exploration.rule = core::ExplorationRule::Counter;
    o.exploration.counterBonus = 2.5f;
    o.initialReward = 0.2f;
    return o;
}

inline core::OnlineValueIterationOptions firstTies(core::OnlineValueIterationOptions o) {
    o.exploration.tieBreak = core::TieBreak::FirstInOrder;
    return o;
}

inline std::vector<OnlineRuleSetup> onlineRuleSetups() {
    std::vector<OnlineRuleSetup> rules;
    rules.push_back({"epsilon-greedy, eps 0.1 (paper)", paperEpsilonGreedy()});
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.epsilon = {1.0f, 0.0f, core::DecayKind::Exponential, 0.995f, 0};
        rules.push_back({"epsilon-greedy, eps 1 * 0.995^t", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.epsilon.start = 0.3f;
        rules.push_back({"epsilon-greedy, eps 0.3", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Softmax;
        o.exploration.temperature.start = 1.0f;
        rules.push_back({"softmax, T 1", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Softmax;
        o.exploration.temperature = {5.0f, 0.05f, core::DecayKind::Exponential, 0.998f, 0};
        rules.push_back({"softmax, T 5 * 0.998^t (>= 0.05)", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Counter;
        o.exploration.counterBonus = 4.0f;
        rules.push_back({"counter, c 4", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Vdbe;
        o.exploration.vdbeSigma = 0.03f;
        rules.push_back({"VDBE, sigma 0.03", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.epsilon.start = 0;
        o.initialReward = 2.0f;
        rules.push_back({"optimistic r0 2, greedy", o});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Softmax;
        o.exploration.temperature.start = 1.0f;
        o.initialReward = 0.5f;
        rules.push_back({"softmax T 1 + optimistic r0 0.5", o});
    }
    rules.push_back({"counter c 2.5 + optimistic r0 0.2", bestRandomTieRule()});
    // The same rules with the first tied action, as a microcontroller's `if (q > best)` loop chooses.
    rules.push_back({"epsilon-greedy, eps 0.1, first ties", firstTies(paperEpsilonGreedy())});
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Counter;
        o.exploration.counterBonus = 4.0f;
        rules.push_back({"counter, c 4, first ties", firstTies(o)});
    }
    {
        core::OnlineValueIterationOptions o = gaitOptions();
        o.epsilon.start = 0;
        o.initialReward = 2.0f;
        rules.push_back({"optimistic r0 2, greedy, first ties", firstTies(o)});
    }
    rules.push_back({"counter c 2.5 + optimistic r0 0.2, first ties", firstTies(bestRandomTieRule())});
    {
        // The counter bonus is in reward units: CS188's moves pay up to 8.7 per step against flat's 1 and
        // rough's 2, so c = 10 is the c that keeps the bonus comparable there (not tuned on flat or rough).
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Counter;
        o.exploration.counterBonus = 10.0f;
        rules.push_back({"counter, c 10, first ties", firstTies(o)});
    }
    rules.push_back({"counter c 3 + optimistic r0 0.3, first ties (best)", bestOnlineRule()});
    return rules;
}

struct QRuleSetup {
    const char* name;
    core::QLearningOptions options;
};

/** Q-learning (alpha 0.5, gamma 0.95) with each rule; parameters taken over from the online agent, not tuned. */
inline std::vector<QRuleSetup> qLearningRuleSetups() {
    core::QLearningOptions base;
    base.alpha = 0.5f;
    base.gamma = kGaitGamma;
    std::vector<QRuleSetup> rules;
    rules.push_back({"epsilon-greedy, eps 0.1", base});
    {
        core::QLearningOptions o = base;
        o.exploration.rule = core::ExplorationRule::Softmax;
        o.exploration.temperature.start = 1.0f;
        rules.push_back({"softmax, T 1", o});
    }
    {
        core::QLearningOptions o = base;
        o.exploration.rule = core::ExplorationRule::Counter;
        o.exploration.counterBonus = 4.0f;
        rules.push_back({"counter, c 4", o});
    }
    {
        core::QLearningOptions o = base;
        o.exploration.rule = core::ExplorationRule::Vdbe;
        o.exploration.vdbeSigma = 0.03f;
        rules.push_back({"VDBE, sigma 0.03", o});
    }
    {
        core::QLearningOptions o = base;
        o.epsilon.start = 0;
        o.initialValue = 40.0f;  // 2 / (1 - gamma): the largest reward forever
        rules.push_back({"optimistic Q0 40, greedy", o});
    }
    return rules;
}

}  // namespace crawlerlab::bench

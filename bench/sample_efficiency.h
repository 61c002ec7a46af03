// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Sample efficiency of the exploration rules: how many learning
// steps the online value-iteration agent (Algorithm 1) or Q-learning needs
// until the greedy policy's cycle from the start, followed through the true
// world, first pays the optimal average reward. Shared by
// bench/sample_efficiency_bench.cpp, which prints the tables in docs/performance.md, and the GoogleTests that
// guard its claims. The worlds are in bench/gait_problems.h, the rules in bench/exploration_setups.h.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "bench/gait_problems.h"
#include "core/online_value_iteration.h"
#include "core/q_learning.h"

namespace crawlerlab::bench {

/** Steps in which a run counts as having found the gait for the "within" share. */
constexpr int kSampleEfficiencyWindow = 1000;

/** Whether a cycle pays the optimal average `target` (core::isBestGait: to a relative 1e-4, so that every scale of
 *  a world is judged alike). */
inline bool reachesGait(const core::PolicyCycle& c, core::Value target) {
    core::PolicyCycle best{};
    best.found = true;
    best.averageReward = target;
    return core::isBestGait(c, best);
}

/**
 * Steps of the online agent with `options` on `world` until the greedy cycle of its belief, with the true
 * rewards, first reaches `optimalAverage`; -1 if not within `limit`. The gait is checked after every learn().
 * `pairsTried`, if given, receives the number of distinct (s, a) learned from by then (by the end if never).
 */
inline int onlineStepsToGaitIn(const core::GridWorld& world, core::Value optimalAverage,
                               const core::OnlineValueIterationOptions& options, uint32_t seed,
                               int limit = kSampleEfficiencyWindow, int* pairsTried = nullptr) {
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
    std::vector<bool> tried(counts.size());
    int distinct = 0;
    for (int t = 1; t <= limit; ++t) {
        const int a = agent.act(s, rng);
        const core::StateId i = s * core::kActionCount + a;
        agent.learn(s, a, truth.reward[i]);
        if (!tried[i]) {
            tried[i] = true;
            ++distinct;
        }
        if (pairsTried) *pairsTried = distinct;
        s = truth.next[i];
        const core::PolicyCycle c =
            core::greedyCycleIn(agent.model(), agent.values(), options.gamma, truth.model, world.start, policy.data());
        if (reachesGait(c, optimalAverage)) return t;
    }
    return -1;
}

/** onlineStepsToGaitIn() on a problem, with `options` at the problem's gamma. */
inline int onlineStepsToGait(const GaitProblem& problem, core::OnlineValueIterationOptions options, uint32_t seed,
                             int limit = kSampleEfficiencyWindow) {
    options.gamma = problem.gamma;
    return onlineStepsToGaitIn(problem.world, problem.optimalAverage, options, seed, limit);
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

inline int qLearningStepsToGait(const GaitProblem& problem, core::QLearningOptions options, uint32_t seed,
                                int limit = kSampleEfficiencyWindow) {
    options.gamma = problem.gamma;
    return qLearningStepsToGaitIn(problem.world, problem.optimalAverage, options, seed, limit);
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

constexpr uint32_t kSampleEfficiencySeeds = 100;  ///< seeds 1..100 are reported
constexpr uint32_t kTuningSeedsFrom = 101;        ///< seeds 101..200 were tuned on, never reported

template <typename Run>
SampleEfficiency measureSeeds(Run run, uint32_t first = 1) {
    std::vector<int> steps;
    for (uint32_t seed = first; seed < first + kSampleEfficiencySeeds; ++seed) steps.push_back(run(seed));
    return summarise(steps);
}

}  // namespace crawlerlab::bench

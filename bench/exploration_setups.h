// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The exploration rules of the sample-efficiency tables in docs/performance.md, with their parameters.
#include <vector>

#include "bench/sample_efficiency.h"

namespace crawlerlab::bench {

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
 * The best rule: the scale-free counter rule (core::ExplorationRule::RangeCounter) with c 2 and rho 0.1 in units
 * of the reward range seen so far and TieBreak::RepeatLast, tuned on seeds 101-200 of flat, rough and the robot's
 * three 5x5 surfaces (docs/performance.md has the grid). One parameter set for every world and reward scale.
 */
inline core::OnlineValueIterationOptions bestOnlineRule() {
    core::OnlineValueIterationOptions o = gaitOptions();
    o.exploration = core::rangeCounterExploration();
    return o;
}

/** The scale-free counter rule with plain random ties: what RepeatLast adds. */
inline core::OnlineValueIterationOptions rangeCounterRandomTies() {
    core::OnlineValueIterationOptions o = bestOnlineRule();
    o.exploration.tieBreak = core::TieBreak::Random;
    return o;
}

/**
 * The best rule before the scale-free one: counter-based, c = 3, with optimistic initial rewards r0 = 0.3 and the
 * first tied action (TieBreak::FirstInOrder). With first-in-order ties the counter rule draws no random number at
 * all: the run is the same for every seed, so the seeds 101-200 it was tuned on say nothing about seeds 1-100. It
 * was chosen as the middle of the (c, r0) region in which flat and rough both stay at 60 / <= 43 steps.
 */
inline core::OnlineValueIterationOptions counterFirstTiesRule() {
    core::OnlineValueIterationOptions o = gaitOptions();
    o.exploration.rule = core::ExplorationRule::Counter;
    o.exploration.counterBonus = 3.0f;
    o.exploration.tieBreak = core::TieBreak::FirstInOrder;
    o.initialReward = 0.3f;
    return o;
}

/** The best rule in reward units with seeded random ties: counter-based, c = 2.5, optimistic r0 = 0.2. */
inline core::OnlineValueIterationOptions counterRandomTiesRule() {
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
    rules.push_back({"counter c 2.5 + optimistic r0 0.2", counterRandomTiesRule()});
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
    rules.push_back({"counter c 2.5 + optimistic r0 0.2, first ties", firstTies(counterRandomTiesRule())});
    {
        // The counter bonus is in reward units: CS188's moves pay up to 8.7 per step against flat's 1 and
        // rough's 2, so c = 10 is the c that keeps the bonus comparable there (not tuned on flat or rough).
        core::OnlineValueIterationOptions o = gaitOptions();
        o.exploration.rule = core::ExplorationRule::Counter;
        o.exploration.counterBonus = 10.0f;
        rules.push_back({"counter, c 10, first ties", firstTies(o)});
    }
    rules.push_back({"counter c 3 + optimistic r0 0.3, first ties", counterFirstTiesRule()});
    rules.push_back({"scale-free counter c 2 + rho 0.1, random ties", rangeCounterRandomTies()});
    rules.push_back({"scale-free counter c 2 + rho 0.1, ties repeat last (best)", bestOnlineRule()});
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
    {
        core::QLearningOptions o = base;
        o.exploration = core::rangeCounterExploration();
        rules.push_back({"scale-free counter c 2 + rho 0.1, ties repeat last", o});
    }
    return rules;
}

}  // namespace crawlerlab::bench

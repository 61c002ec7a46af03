// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The agent-environment loop of `learn` on a grid world: the online
// value-iteration agent (Algorithm 1) or Q-learning / SARSA from core/, the
// world as the environment. The plugin runner replaces this in a later step.
#include <QString>
#include <memory>
#include <vector>

#include "core/online_value_iteration.h"
#include "core/q_learning.h"
#include "sdk/planning.h"

namespace crawlerlab::cli {

enum class Algorithm { ValueIteration, QLearning, Sarsa };

struct LearnSettings {
    Algorithm algorithm = Algorithm::ValueIteration;
    core::Value gamma = 0.9f;
    core::Value epsilon = 0.1f;
    core::Value alpha = 0.5f;
    uint32_t seed = 1;
    int episodeLimit = 10000;  ///< steps before an episode is cut off
};

struct StepRecord {
    long long step;
    core::StateId state;
    int action;
    core::Value reward;
    core::StateId next;
    bool episodeEnded;
};

class LearningLoop {
public:
    LearningLoop(const World& world, const LearnSettings& settings);

    /** One action: choose, step the world, learn. */
    StepRecord step();

    long long steps() const { return steps_; }
    long long episodes() const { return episodes_; }
    core::StateId state() const { return state_; }

    /** V(s): the agent's values, or max_a Q(s,a). */
    std::vector<core::Value> values() const;
    /** The greedy policy with ties. */
    std::vector<core::ActionMask> policy() const;
    /** The greedy policy's cycle from the start, with the world's true rewards. */
    CycleReport cycle() const;

private:
    const World& world_;
    core::GridWorld view_;
    LearnSettings settings_;
    core::Rng agentRng_, worldRng_;
    std::vector<core::StateId> next_;
    std::vector<core::Value> table_, values_;
    std::vector<core::ActionMask> visited_;
    std::unique_ptr<core::OnlineValueIteration> online_;
    std::unique_ptr<core::QLearning> qlearning_;
    core::StateId state_;
    long long steps_ = 0, episodes_ = 0;
    int episodeSteps_ = 0;
};

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// core::QLearning (Q-learning or SARSA) as an Agent. It needs only the
// actions of each state, so it works with environments without a model.
#include <memory>
#include <vector>

#include "core/q_learning.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab {

class QLearningAgent : public Agent {
public:
    static ParameterDescriptions parameterDescriptions();

    bool reset(const EnvironmentInfo& environment, QString* error) override;
    int act(core::StateId state) override;
    void learn(const Transition& transition) override;
    void endEpisode() override;
    AgentSnapshot snapshot() const override;
    StepInfo stepInfo() const override;
    bool setParameters(const ParameterSet& parameters, QString* error) override;
    void seed(uint32_t seed) override { seed_ = seed; }
    /** A session file's Q and visited marks, into the tables of reset(). */
    bool restore(const AgentSnapshot& snapshot, QString* error) override;

private:
    bool inRange(core::StateId state) const {
        return state >= 0 && state < static_cast<core::StateId>(visited_.size());
    }

    core::QLearningOptions options_;
    uint32_t seed_ = 1;
    core::Rng rng_;
    EnvironmentInfo environment_;
    std::vector<core::Value> q_;
    std::vector<core::ActionMask> visited_;
    std::vector<uint16_t> counts_;           ///< the counter rule's n(s,a)
    std::vector<core::Value> stateEpsilon_;  ///< VDBE's epsilon(s)
    std::unique_ptr<core::QLearning> learner_;
    core::Value lastError_ = 0;
};

}  // namespace crawlerlab

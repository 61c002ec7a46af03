// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// core::OnlineValueIteration (Algorithm 1 of the paper) as an Agent. It owns
// the tables the core algorithm works on: delta(s,a) taken from the
// environment's model, the learned rewards, V and the visited marks.
#include <memory>
#include <vector>

#include "core/online_value_iteration.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab {

class ValueIterationAgent : public Agent {
public:
    static ParameterDescriptions parameterDescriptions();

    bool reset(const EnvironmentInfo& environment, QString* error) override;
    int act(core::StateId state) override;
    void learn(const Transition& transition) override;
    AgentSnapshot snapshot() const override;
    StepInfo stepInfo() const override;
    bool setParameters(const ParameterSet& parameters, QString* error) override;
    void seed(uint32_t seed) override { seed_ = seed; }

private:
    core::OnlineValueIterationOptions options_;
    uint32_t seed_ = 1;
    core::Rng rng_;
    std::vector<core::StateId> next_;
    std::vector<core::Value> rewards_, values_;
    std::vector<core::ActionMask> visited_;
    std::unique_ptr<core::OnlineValueIteration> online_;
    core::Value residual_ = 0;
};

}  // namespace crawlerlab

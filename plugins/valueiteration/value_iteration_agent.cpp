// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "value_iteration_agent.h"

#include "core/deterministic_model.h"
#include "sdk/world.h"

namespace crawlerlab {

ParameterDescriptions ValueIterationAgent::parameterDescriptions() {
    return {
        ParameterDescription::real(QStringLiteral("gamma"), QStringLiteral("Discount γ"), 0.9, 0, 1,
                                   QStringLiteral("Weight of future rewards; the paper's flat surface needs 0.95 "
                                                  "for the optimal gait")),
        ParameterDescription::real(QStringLiteral("epsilon"), QStringLiteral("Exploration ε"), 0.1, 0, 1,
                                   QStringLiteral("Probability of a random action instead of the greedy one")),
        ParameterDescription::choice(QStringLiteral("mode"), QStringLiteral("Mode"), {QStringLiteral("online")},
                                     QStringLiteral("online"),
                                     QStringLiteral("online: Algorithm 1, learn R(s,a), one sweep per action")),
    };
}

bool ValueIterationAgent::setParameters(const ParameterSet& parameters, QString* error) {
    const std::optional<ParameterSet> p = resolveParameters(parameterDescriptions(), parameters, error);
    if (!p) return false;
    options_.gamma = static_cast<core::Value>(p->value(QStringLiteral("gamma")).toDouble());
    options_.epsilon.start = static_cast<core::Value>(p->value(QStringLiteral("epsilon")).toDouble());
    if (online_) online_->setOptions(options_);
    return true;
}

bool ValueIterationAgent::reset(const EnvironmentInfo& environment, QString* error) {
    if (!environment.model) {
        if (error) *error = QStringLiteral("value iteration needs an environment with a model (the moves δ(s,a))");
        return false;
    }
    const core::StateId states = environment.model->stateCount();
    next_.assign(states * core::kActionCount, core::kNoState);
    rewards_.assign(next_.size(), 0);
    values_.assign(states, 0);
    visited_.assign(states, 0);
    // Algorithm 1 knows the moves but not the rewards: the model's reward table is built and thrown away.
    std::vector<core::Value> knownRewards(next_.size());
    core::buildDeterministicModel(environment.model->view(), next_.data(), knownRewards.data());
    online_ = std::make_unique<core::OnlineValueIteration>(states, next_.data(), rewards_.data(), values_.data(),
                                                           visited_.data());
    online_->setOptions(options_);
    rng_.reseed(seed_);
    residual_ = 0;
    return true;
}

int ValueIterationAgent::act(core::StateId state) {
    if (!online_ || state < 0 || state >= static_cast<core::StateId>(values_.size())) return -1;
    return online_->act(state, rng_);
}

void ValueIterationAgent::learn(const Transition& transition) {
    if (!online_ || transition.action < 0 || transition.state < 0 ||
        transition.state >= static_cast<core::StateId>(values_.size()))
        return;
    residual_ = online_->learn(transition.state, transition.action, transition.reward);
}

StepInfo ValueIterationAgent::stepInfo() const {
    StepInfo info;
    if (!online_) return info;
    info.epsilon = online_->epsilonNow();
    info.residual = residual_;
    return info;
}

AgentSnapshot ValueIterationAgent::snapshot() const {
    AgentSnapshot s;
    if (!online_) return s;
    s.values = values_;
    s.rewards = rewards_;
    s.visited = visited_;
    s.policy.resize(values_.size());
    for (core::StateId state = 0; state < static_cast<core::StateId>(values_.size()); ++state)
        s.policy[state] = online_->greedy(state);
    s.epsilon = online_->epsilonNow();
    s.bellmanResidual = residual_;
    s.steps = online_->steps();
    return s;
}

}  // namespace crawlerlab

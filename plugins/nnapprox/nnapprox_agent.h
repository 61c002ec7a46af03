// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The neural V-function as an Agent, in two modes over FittedValueIteration:
//  - fitted: one learn() is one iteration of fitted value iteration on the environment's model (targets
//    max_a r(s,a) + gamma V(delta(s,a)) over all states, `epochs` epochs); acts greedily on the network;
//  - online: Algorithm 1 of the paper with the network in place of the table: delta(s,a) known, r(s,a)
//    learned from the transitions, epsilon-greedy on r + gamma V(delta), one iteration per learn().
// The step's residual is the training error (MSE) of the iteration's last epoch; it turns NaN when the
// network diverges (a non-finite error or weight), which makes the runner stop the run with a message.
#include <vector>

#include "core/rng.h"
#include "fitted_value_iteration.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab {

class NnApproxAgent : public Agent {
public:
    enum class Mode { Fitted, Online };

    static ParameterDescriptions parameterDescriptions();

    /** "16", "16,16", "16x16" or "16 16": the hidden layer sizes; false for anything else. */
    static bool parseHidden(const QString& text, std::vector<int>* sizes, QString* error);

    /** The mode, network and encoding change at the next reset(); the rest at once. */
    bool setParameters(const ParameterSet& parameters, QString* error) override;
    bool reset(const EnvironmentInfo& environment, QString* error) override;
    int act(core::StateId state) override;
    void learn(const Transition& transition) override;
    AgentSnapshot snapshot() const override;
    StepInfo stepInfo() const override;
    void seed(uint32_t seed) override { seed_ = seed; }

    const FittedValueIteration& fitted() const { return fitted_; }

private:
    bool inRange(core::StateId s) const { return ready_ && s >= 0 && s < states_; }
    core::Value epsilonNow() const { return mode_ == Mode::Online ? epsilon_ : 0; }

    Mode mode_ = Mode::Fitted;
    core::Value gamma_ = 0.95f;
    core::Value epsilon_ = 0.1f;
    int epochs_ = 50;
    NetworkOptions network_;
    TrainerOptions trainer_;
    uint32_t seed_ = 1;
    core::Rng rng_;
    FittedValueIteration fitted_;
    std::vector<core::ActionMask> visited_;
    core::StateId states_ = 0;
    bool ready_ = false;
    double residual_ = 0;
    long long steps_ = 0;
};

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Value iteration as an Agent, in three modes over one set of tables:
//  - online: core::OnlineValueIteration (Algorithm 1 of the paper) with delta(s,a)
//    taken from the environment's model, the learned rewards, V and the visited marks;
//  - planner: core::ValueIterationPlanner on the full known model, one sweep per
//    learn() (the GUI's "next iteration"), acting greedily on the current V;
//  - evaluation: the same planner with the equiprobable random policy's backup
//    (policy evaluation, Sutton & Barto 2018, section 4.1), acting uniformly at random.
#include <memory>
#include <vector>

#include "core/online_value_iteration.h"
#include "core/value_iteration.h"
#include "sdk/plugin/agent.h"
#include "sdk/world.h"

namespace crawlerlab {

class ValueIterationAgent : public Agent {
public:
    enum class Mode { Online, Planner, Evaluation };

    static ParameterDescriptions parameterDescriptions();

    /**
     * The mode and sweep kind change at the next reset(); gamma, epsilon, theta and the exploration parameters at
     * once (a new initial_reward is written into the moves not yet tried).
     */
    bool setParameters(const ParameterSet& parameters, QString* error) override;
    bool reset(const EnvironmentInfo& environment, QString* error) override;
    int act(core::StateId state) override;
    void learn(const Transition& transition) override;
    AgentSnapshot snapshot() const override;
    StepInfo stepInfo() const override;
    void seed(uint32_t seed) override { seed_ = seed; }
    /** A session file's V (all modes), learned R and visited marks (online), into the tables of reset(). */
    bool restore(const AgentSnapshot& snapshot, QString* error) override;

private:
    bool planning() const { return planner_ != nullptr; }
    bool inRange(core::StateId state) const { return state >= 0 && state < static_cast<core::StateId>(values_.size()); }
    core::PlannerOptions plannerOptions() const;
    void resetOnline();
    void resetPlanner();
    int actPlanning(core::StateId state);
    AgentSnapshot planningSnapshot() const;

    Mode mode_ = Mode::Online;
    core::OnlineValueIterationOptions options_;
    core::SweepMode sweepMode_ = core::SweepMode::Synchronous;
    core::Value theta_ = 1e-4f;
    uint32_t seed_ = 1;
    core::Rng rng_;
    // The model, copied at reset(): the planner's GridWorld view points into it.
    World world_;
    std::vector<core::StateId> next_;
    std::vector<core::Value> rewards_, values_, secondValues_;
    std::vector<uint8_t> divergenceMarks_;  ///< the planner's scratch for its divergence proof at γ = 1
    std::vector<core::ActionMask> visited_;
    std::vector<uint16_t> counts_;           ///< online: the counter rule's n(s,a)
    std::vector<core::Value> stateEpsilon_;  ///< online: VDBE's epsilon(s)
    std::unique_ptr<core::OnlineValueIteration> online_;
    std::unique_ptr<core::ValueIterationPlanner> planner_;
    core::Value residual_ = 0;
    long long steps_ = 0;  ///< learn() calls of the planning modes (online counts its own)
};

}  // namespace crawlerlab

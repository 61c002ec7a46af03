// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Algorithm 1 of the paper, "value iteration on robot": the grid moves
// delta(s, a) are known, the rewards are learned from experience, and after
// every action one full value-iteration sweep runs over all states.
#include "core/deterministic_model.h"
#include "core/exploration.h"

namespace crawlerlab {
namespace core {

struct OnlineValueIterationOptions {
    Value gamma = 0.9f;
    EpsilonSchedule epsilon;
    /** In place, as Algorithm 1's loop writes V(s) while it sweeps. */
    bool inPlace = true;
};

class OnlineValueIteration {
public:
    /**
     * `next` is delta (states*4, kNoState where an action is not available).
     * The agent owns nothing: `rewards` (states*4), `values` (states) and
     * `visited` (states) are the caller's; `scratch` (states) is needed only
     * for synchronous sweeps and may be null.
     */
    OnlineValueIteration(StateId states, const StateId* next, Value* rewards, Value* values, ActionMask* visited,
                         Value* scratch = nullptr);

    /** Lines 1-2: V = 0, r = 0, nothing visited, step count 0. */
    void reset();

    void setOptions(const OnlineValueIterationOptions& options) { options_ = options; }
    const OnlineValueIterationOptions& options() const { return options_; }

    /** Lines 5-10: epsilon-greedy on r(s,a) + gamma V(delta(s,a)). -1 in a dead end. */
    int act(StateId s, Rng& rng);

    /** Lines 12-16: store r(s,a), then one sweep over all states. Returns the sweep's residual. */
    Value learn(StateId s, int action, Value reward);

    /** The greedy actions of `s` with ties kept (line 15's pi(s)). */
    ActionMask greedy(StateId s) const;

    /** The agent's belief: delta with its learned reward table. */
    DeterministicModel model() const;

    int32_t steps() const { return steps_; }
    Value epsilonNow() const { return options_.epsilon.at(steps_); }
    const Value* values() const { return values_; }
    const Value* rewards() const { return rewards_; }
    const ActionMask* visited() const { return visited_; }

private:
    StateId states_;
    const StateId* next_;
    Value* rewards_;
    Value* values_;
    ActionMask* visited_;
    Value* scratch_;
    OnlineValueIterationOptions options_;
    int32_t steps_;
};

}  // namespace core
}  // namespace crawlerlab

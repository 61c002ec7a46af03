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
    /**
     * The action-selection rule on r(s,a) + gamma V(delta(s,a)); the default
     * is epsilon-greedy with `epsilon`, exactly Algorithm 1. Counter and VDBE
     * need storage (setExplorationStorage()). For VDBE the value difference
     * of a step on (s,a) is |V(s) after the step's sweep - V(s) before the
     * reward was stored|: the agent has no Q table, and V(s) is the value of
     * the state the step learned in.
     */
    ExplorationOptions exploration;
    /**
     * Optimistic initial values: r(s,a) of every available (s,a) not yet
     * visited, so that planning draws the agent to try it (0 = Algorithm 1's
     * r = 0). Replaced by the observed reward on the first visit. The
     * RangeCounter rule uses rangeOptimism times the reward range's unit instead.
     */
    Value initialReward = 0;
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

    /**
     * Lines 1-2: V = 0, r = 0 (r = initialReward where an action is
     * available), nothing visited, step count 0, exploration storage reset.
     */
    void reset();

    /**
     * New options. A changed `initialReward` is written into r(s,a) of every
     * available, not yet visited (s,a); a changed `exploration.vdbeInitialEpsilon`
     * into epsilon(s) of every state not yet visited. Nothing else is touched.
     */
    void setOptions(const OnlineValueIterationOptions& options);

    /**
     * Caller-owned storage for the counter rule (states*4 counts) and VDBE
     * (states epsilons); either may be null. Resets that storage.
     */
    void setExplorationStorage(const ExplorationStorage& storage);
    const Explorer& explorer() const { return explorer_; }
    const OnlineValueIterationOptions& options() const { return options_; }

    /**
     * Lines 5-10: epsilon-greedy on r(s,a) + gamma V(delta(s,a)), or the rule
     * of `options().exploration`. -1 in a dead end.
     */
    int act(StateId s, Rng& rng);

    /**
     * Lines 12-16: store r(s,a), then one sweep over all states. Returns the sweep's residual. Under the
     * RangeCounter rule a reward that widens the range first rewrites r(s,a) of the pairs not yet tried to
     * rangeOptimism times the new unit; the first reward that is not 0 also multiplies V by the new unit, since
     * V then holds nothing but the optimism in the placeholder unit 1 (reward_range.h): so the agent acts as
     * if it had known the unit from the start, and rewards times k give the same actions.
     */
    Value learn(StateId s, int action, Value reward);

    /** r(s,a) of an available pair not yet tried: initialReward, or the RangeCounter rule's optimism. */
    Value unvisitedReward() const;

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
    void writeUnvisitedRewards();

    StateId states_;
    const StateId* next_;
    Value* rewards_;
    Value* values_;
    ActionMask* visited_;
    Value* scratch_;
    OnlineValueIterationOptions options_;
    int32_t steps_;
    Explorer explorer_;
};

}  // namespace core
}  // namespace crawlerlab

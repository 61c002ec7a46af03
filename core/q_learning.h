// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Q-learning (Watkins 1989) and SARSA (Rummery & Niranjan 1994) on a table
// Q(s,a) the caller owns. The environment is anything that tells the
// available actions; no model is needed.
#include "core/exploration.h"

namespace crawlerlab {
namespace core {

struct QLearningOptions {
    Value alpha = 0.5f;
    Value gamma = 0.9f;
    EpsilonSchedule epsilon;
    /** SARSA: the target uses the next action actually chosen, not the max. */
    bool sarsa = false;
    /**
     * Q(s,a) after reset(); a high value explores optimistically. Under the RangeCounter rule a pair not yet
     * tried holds rangeOptimism u / (1 - gamma) instead, u the reward range's unit (rewritten when it changes,
     * and Q rescaled at the first reward that is not 0, as the online agent does).
     */
    Value initialValue = 0;
    /**
     * The action-selection rule on Q(s, .); the default is epsilon-greedy
     * with `epsilon`. Counter and VDBE need storage (setExplorationStorage()).
     * VDBE's value difference is |Q_{t+1}(s,a) - Q_t(s,a)| = |alpha * TD error|
     * (Tokic 2010).
     */
    ExplorationOptions exploration;
};

class QLearning {
public:
    /** `q` holds states*4 values, `visited` one mask per state; both the caller's. */
    QLearning(StateId states, Value* q, ActionMask* visited);

    void reset();

    void setOptions(const QLearningOptions& options);

    /**
     * Caller-owned storage for the counter rule (states*4 counts) and VDBE
     * (states epsilons); either may be null. Resets that storage.
     */
    void setExplorationStorage(const ExplorationStorage& storage) {
        explorer_.attach(states_, storage, options_.exploration);
    }
    const Explorer& explorer() const { return explorer_; }
    const QLearningOptions& options() const { return options_; }

    /**
     * Epsilon-greedy on Q(s, .), or the rule of `options().exploration`. For SARSA, the action already chosen for
     * this state by learn() is returned, so the update used the action taken.
     */
    int act(StateId s, ActionMask available, Rng& rng);

    /**
     * The update for (s, a, r, s'). `nextAvailable` are the actions of s'
     * (none when s' is terminal). SARSA chooses its next action here with
     * `rng`. Returns the temporal-difference error.
     */
    Value learn(StateId s, int action, Value reward, StateId next, ActionMask nextAvailable, bool terminal,
                Rng& rng);

    /** Marks the end of an episode: a pending SARSA action is dropped. */
    void endEpisode() { pendingState_ = kNoState; }

    ActionMask greedy(StateId s, ActionMask available) const;

    /** Q(s,a) of a pair not yet tried: initialValue, or the RangeCounter rule's optimism. */
    Value unvisitedValue() const;

    /** max over available a of Q(s,a); 0 when none. */
    Value stateValue(StateId s, ActionMask available) const;

    int32_t steps() const { return steps_; }
    Value epsilonNow() const { return options_.epsilon.at(steps_); }
    const Value* table() const { return q_; }
    const ActionMask* visited() const { return visited_; }

private:
    void writeUnvisitedValues();

    StateId states_;
    Value* q_;
    ActionMask* visited_;
    QLearningOptions options_;
    int32_t steps_;
    StateId pendingState_;
    int pendingAction_;
    Explorer explorer_;
    StateId actedState_;  ///< the state of the last act(), whose actions were `actedAvailable_`
    ActionMask actedAvailable_;
};

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The cycle a deterministic policy ends in, and its average reward: the
// crawler's speed, "the ratio of the cumulated reward and the number of
// actions within the cycle" (paper, Class Room Experience).
#include "core/deterministic_model.h"

namespace crawlerlab {
namespace core {

struct PolicyCycle {
    bool found;           ///< false when the path ends (terminal, dead end, no action)
    StateId entry;        ///< first state of the cycle reached from the start
    int32_t leadIn;       ///< steps from the start to `entry`
    int32_t length;       ///< actions in the cycle
    Value totalReward;    ///< reward cumulated over one round of the cycle
    Value averageReward;  ///< totalReward / length
};

/**
 * Follows `policy` from `from` through `model`, taking the first action of
 * each state's mask (firstAction(): up, down, left, right). Uses Brent's
 * cycle detection, so it needs no memory of visited states.
 */
PolicyCycle findPolicyCycle(const DeterministicModel& model, const ActionMask* policy, StateId from);

/**
 * Writes the cycle's states (starting at `entry`) and actions into the
 * arrays, at most `capacity` of each; returns how many were written.
 */
int32_t listPolicyCycle(const DeterministicModel& model, const ActionMask* policy, const PolicyCycle& cycle,
                        StateId* states, uint8_t* actions, int32_t capacity);

/**
 * The cycle of the greedy policy of `belief` with `values` (first tied action),
 * with its rewards taken from `truth` instead: how fast a learner's current
 * gait really is. `policy` is scratch for belief.states masks.
 */
PolicyCycle greedyCycleIn(const DeterministicModel& belief, const Value* values, Value gamma,
                          const DeterministicModel& truth, StateId from, ActionMask* policy);

}  // namespace core
}  // namespace crawlerlab

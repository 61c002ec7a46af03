// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A deterministic model as two tables: the successor delta(s, a) and the
// reward r(s, a). It is what Algorithm 1 plans with (the grid moves are known,
// the rewards are learned), and what the policy cycle is followed through.
#include "core/grid_world.h"

namespace crawlerlab {
namespace core {

struct DeterministicModel {
    StateId states;
    const StateId* next;  ///< states*4, kNoState where the action is not available
    const Value* reward;  ///< states*4
};

/**
 * Fills `next` and `reward` (each rows*cols*4) with the intended outcome of
 * every (state, action) of `world`: the world as Algorithm 1 sees it.
 */
void buildDeterministicModel(const GridWorld& world, StateId* next, Value* reward);

inline ActionMask modelActions(const DeterministicModel& m, StateId s) {
    ActionMask mask = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (m.next[s * kActionCount + a] != kNoState) mask |= actionBit(a);
    return mask;
}

/** Q(s,a) = r(s,a) + gamma V(delta(s,a)) for every action into `q`; returns the available actions. */
ActionMask modelActionValues(const DeterministicModel& m, const Value* values, Value gamma, StateId s,
                             Value q[kActionCount]);

/** The greedy actions of `s` in the model, ties kept. */
ActionMask modelGreedyActions(const DeterministicModel& m, const Value* values, Value gamma, StateId s);

/**
 * One optimal sweep V(s) = max_a r(s,a) + gamma V(delta(s,a)) over the model;
 * in place when `from == to`. Returns the residual max |V_k - V_{k-1}|.
 */
Value sweepModel(const DeterministicModel& m, Value gamma, const Value* from, Value* to);

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// When value iteration at γ = 1 diverges, and how to be sure of it (docs/cli.md, "When the sweeps stop"). A residual
// that stops shrinking proves nothing: it also stalls at float precision, and slow chains (the random walk on the cliff
// needs 65 000 steps on average) shrink it for tens of thousands of sweeps. So the planner stops as diverging only on a
// proof, one of:
//
//  1. A closed set that gains. A set C of states such that, from the vector W, one backup gains at least δ at
//     every state of C, and the transitions it takes stay in C (for the optimal backup: some action of each state
//     gains, with all its outcomes in C; for a policy's backup: all the policy's outcomes are in C). Backups are
//     monotone and shift with a constant, so k more backups from W gain at least k·δ on C: those values grow
//     without bound, whatever they would have done otherwise.
//  2. A closed set that loses: the same with "loses at least δ", where for the optimal backup every action must
//     lose and keep all its outcomes in C (no way out): the values fall without bound.
//  3. In a world without slip, a cycle of one policy whose rewards add up to more than zero: following it forever
//     collects unbounded reward, so the optimal values grow without bound (and a given policy's values grow, or
//     fall for a negative cycle). This catches gaits whose gain comes in bursts (the crawler's: +1 on four moves
//     of ten), where one backup does not gain everywhere at once.
//
// δ and "more than zero" are margins well above the float rounding of the computation, so a proof is never
// wrong; no proof does not mean convergence (an oscillation without gain has none, and runs to the sweep limit).
// Freestanding like the rest of core/: the caller owns the scratch.
#include "core/bellman.h"

namespace crawlerlab {
namespace core {

enum class Divergence : int8_t { None = 0, Grows = 1, Falls = -1 };

/**
 * Looks for a proof (above) that `backup` at γ = 1 diverges, judged from W = `values`, or from the mean of
 * `values` and `previous` when that is not null (two consecutive synchronous sweeps: the mean evens out the
 * oscillation of period two that grids without slip often have). `policy` for Backup::GivenPolicy. `marks`:
 * rows*cols bytes of scratch. Costs a few sweeps' work.
 */
Divergence provenDivergence(const GridWorld& world, Backup backup, const ActionMask* policy, const Value* values,
                            const Value* previous, uint8_t* marks);

}  // namespace core
}  // namespace crawlerlab

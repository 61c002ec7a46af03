// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Taking a step in a grid world: one outcome drawn by its probability.
#include "core/grid_world.h"
#include "core/rng.h"

namespace crawlerlab {
namespace core {

/**
 * Draws one outcome of (s, action). Deterministic transitions draw no random
 * number, so a seed gives the same run whether or not a world slips.
 * Returns an outcome with next = kNoState when the action is not available.
 */
Outcome sampleTransition(const GridWorld& world, StateId s, int action, Rng& rng);

}  // namespace core
}  // namespace crawlerlab

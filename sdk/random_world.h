// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Grid worlds drawn from a seed: a grader tests students on worlds they never saw, and a teacher who reads a
// failure's seed gets the very same world back. The generator uses core's Rng, so the same seed gives the same
// world on every platform and in every version that keeps this file's rules.
#include <QString>
#include <cstdint>

#include "sdk/world.h"

namespace crawlerlab {

struct RandomWorldSpec {
    uint32_t seed = 1;
    int rows = 5;
    int cols = 5;
    core::Value slip = 0;
    int walls = 0;
    int terminals = 1;
    int cliffs = 0;
    core::Value stepReward = -1;     ///< R(s,a) of every move
    core::Value goalReward = 10;     ///< paid for arriving in a terminal
    core::Value cliffReward = -100;  ///< paid for arriving in a cliff (which puts the agent back on the start)
};

/** Why `spec` cannot be drawn (a size outside 1..64, more special cells than the grid holds, a slip outside [0,1]);
 * empty if it can. */
CRAWLERLAB_SDK_EXPORT QString randomWorldProblem(const RandomWorldSpec& spec);

/**
 * The world of `spec`: the start, the terminals, walls and cliffs on distinct cells chosen uniformly by the seed,
 * every move paying stepReward. `spec` must be valid (randomWorldProblem() empty).
 */
CRAWLERLAB_SDK_EXPORT World randomWorld(const RandomWorldSpec& spec);

/** "random world, seed 17: 5x6, slip 0.1, walls 3, terminals 1, cliffs 2": what a report says to find it again. */
CRAWLERLAB_SDK_EXPORT QString randomWorldText(const RandomWorldSpec& spec);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Action selection: greedy with seeded tie-breaking, and epsilon-greedy with
// an optional decay schedule ("epsilon could be set to a high value at the
// beginning of the learning process and then be decreased over time", paper).
#include "core/rng.h"

namespace crawlerlab {
namespace core {

enum class DecayKind : uint8_t {
    Constant,     ///< epsilon(t) = start
    Exponential,  ///< epsilon(t) = max(end, start * rate^t)
    Linear        ///< from start to end over `steps` steps, then end
};

struct EpsilonSchedule {
    Value start = 0.1f;
    Value end = 0;
    DecayKind kind = DecayKind::Constant;
    Value rate = 1;     ///< per-step factor for Exponential
    int32_t steps = 0;  ///< duration for Linear

    /** Epsilon at step t (t = 0 is the first action). */
    Value at(int32_t t) const;
};

/**
 * The greedy action among `available` by `q`, ties broken uniformly at random
 * (the documented, seeded tie rule for agents). -1 when nothing is available.
 */
int greedyAction(const Value q[kActionCount], ActionMask available, Rng& rng);

/** The tied-best actions of `q` among `available`. */
ActionMask bestActions(const Value q[kActionCount], ActionMask available);

/**
 * With probability epsilon a uniformly random available action, otherwise
 * greedyAction(). Always draws one uniform number first, so the stream of
 * random numbers does not depend on the values.
 */
int epsilonGreedyAction(const Value q[kActionCount], ActionMask available, Value epsilon, Rng& rng);

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/exploration.h"

#include <math.h>

#include "core/bellman.h"

namespace crawlerlab {
namespace core {

Value EpsilonSchedule::at(int32_t t) const {
    switch (kind) {
    case DecayKind::Exponential: return maxValue(end, start * powf(rate, static_cast<Value>(t)));
    case DecayKind::Linear:
        if (steps <= 0 || t >= steps) return end;
        return start + (end - start) * (static_cast<Value>(t) / static_cast<Value>(steps));
    default: return start;
    }
}

ActionMask bestActions(const Value q[kActionCount], ActionMask available) {
    Value best = 0;
    bool any = false;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(available, a) && (!any || q[a] > best)) {
            best = q[a];
            any = true;
        }
    ActionMask ties = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(available, a) && valuesTie(q[a], best)) ties |= actionBit(a);
    return ties;
}

int greedyAction(const Value q[kActionCount], ActionMask available, Rng& rng) {
    const ActionMask ties = bestActions(q, available);
    // A single best action needs no random number; ties draw one.
    return actionCount(ties) == 1 ? firstAction(ties) : rng.pickAction(ties);
}

int epsilonGreedyAction(const Value q[kActionCount], ActionMask available, Value epsilon, Rng& rng) {
    if (available == 0) return -1;
    if (rng.uniform() < epsilon) return rng.pickAction(available);
    return greedyAction(q, available, rng);
}

}  // namespace core
}  // namespace crawlerlab

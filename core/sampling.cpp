// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/sampling.h"

namespace crawlerlab {
namespace core {

Outcome sampleTransition(const GridWorld& world, StateId s, int action, Rng& rng) {
    Outcome out[kMaxOutcomes];
    const int n = transitionOutcomes(world, s, action, out);
    if (n == 0) {
        Outcome none = {kNoState, 0, 0};
        return none;
    }
    if (n == 1) return out[0];
    const Value u = rng.uniform();
    Value acc = 0;
    for (int i = 0; i < n - 1; ++i) {
        acc += out[i].probability;
        if (u < acc) return out[i];
    }
    return out[n - 1];
}

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/rng.h"

namespace crawlerlab {
namespace core {

namespace {
uint32_t rotl(uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

// murmur3's 32-bit finaliser: a bijection that mixes every input bit.
uint32_t mix(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}
}  // namespace

void Rng::reseed(uint32_t seed) {
    for (int i = 0; i < 4; ++i) state_[i] = mix(seed + 0x9e3779b9u * static_cast<uint32_t>(i + 1));
    // The all-zero state is the generator's one fixed point.
    if ((state_[0] | state_[1] | state_[2] | state_[3]) == 0) state_[0] = 1;
}

uint32_t Rng::next() {
    const uint32_t result = rotl(state_[1] * 5u, 7) * 9u;
    const uint32_t t = state_[1] << 9;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 11);
    return result;
}

Value Rng::uniform() { return static_cast<Value>(next() >> 8) * (1.0f / 16777216.0f); }

uint32_t Rng::below(uint32_t bound) {
    if (bound == 0) return 0;
    // Reject the top partial block so every residue is equally likely.
    const uint32_t threshold = (0u - bound) % bound;
    for (;;) {
        const uint32_t r = next();
        if (r >= threshold) return r % bound;
    }
}

int Rng::pickAction(ActionMask mask) {
    const int n = actionCount(mask);
    if (n == 0) return -1;
    int k = static_cast<int>(below(static_cast<uint32_t>(n)));
    for (int a = 0; a < kActionCount; ++a) {
        if (!hasAction(mask, a)) continue;
        if (k-- == 0) return a;
    }
    return -1;
}

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include "core/types.h"

namespace crawlerlab {
namespace core {

/**
 * Seeded pseudo-random numbers, the same sequence on every platform.
 *
 * xoshiro128** (Blackman & Vigna 2018): only 32-bit shifts, rotations and
 * one multiply, so it is cheap on the ATmega32 as well as on the host. The
 * seed is spread over the 128-bit state with the murmur3 finaliser, so
 * neighbouring seeds give unrelated streams.
 */
class Rng {
public:
    explicit Rng(uint32_t seed = 1) { reseed(seed); }

    void reseed(uint32_t seed);

    /** The next raw 32-bit number. */
    uint32_t next();

    /** Uniform in [0, 1), 24 bits of resolution (exact in float). */
    Value uniform();

    /** Uniform integer in [0, bound) without modulo bias; 0 if bound is 0. */
    uint32_t below(uint32_t bound);

    /** A uniformly chosen set bit of a non-empty mask; -1 if it is empty. */
    int pickAction(ActionMask mask);

private:
    uint32_t state_[4];
};

}  // namespace core
}  // namespace crawlerlab

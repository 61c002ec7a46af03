// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include "core/rng.h"

using namespace crawlerlab::core;

// The first outputs of xoshiro128** for the state our seeding gives seed 1,
// computed by hand from the reference algorithm (Blackman & Vigna) in
// tests/core/rng_reference.py; they pin the sequence on every platform.
TEST(Rng, SeedOneGivesThePinnedSequence) {
    Rng rng(1);
    const uint32_t expected[] = {2442144158u, 3238099751u, 3819917871u, 2104621829u,
                                2021136066u, 4223536128u, 1515984730u, 2298887649u};
    for (uint32_t e : expected) EXPECT_EQ(rng.next(), e);
}

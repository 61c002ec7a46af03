// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// firmware/hal/byte_ring.h on the host: what a full, an empty and a wrapping
// ring do, against a std::deque as the second method. The ordering of its
// stores is the AVR build's (check_ring_order.py, hal_sim_test.cpp).
#include "firmware/hal/byte_ring.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>

namespace {

// Static storage, as in the HALs: a ring starts zeroed, which is empty.
ByteRing<8> staticRing;

TEST(ByteRing, StartsEmptyInStaticStorage) {
    uint8_t byte = 0x5A;
    EXPECT_TRUE(staticRing.empty());
    EXPECT_FALSE(staticRing.pop(&byte));
    EXPECT_EQ(byte, 0x5A) << "a failed pop must leave the output alone";
}

TEST(ByteRing, HoldsOneLessThanItsSizeAndRefusesWithoutOverwriting) {
    static ByteRing<8> ring;
    EXPECT_EQ(ByteRing<8>::capacity(), 7);
    for (uint8_t i = 0; i < 7; ++i) EXPECT_TRUE(ring.push(static_cast<uint8_t>(10 + i))) << int(i);
    EXPECT_FALSE(ring.push(99)) << "full: one slot stays free";
    EXPECT_FALSE(ring.push(98));
    uint8_t byte;
    for (uint8_t i = 0; i < 7; ++i) {
        ASSERT_TRUE(ring.pop(&byte));
        EXPECT_EQ(byte, 10 + i) << "the refused bytes must not have overwritten the oldest ones";
    }
    EXPECT_FALSE(ring.pop(&byte));
    EXPECT_TRUE(ring.empty());
}

TEST(ByteRing, DiscardDropsWhatWasPushedAndKeepsWorking) {
    static ByteRing<4> ring;
    ring.push(1);
    ring.push(2);
    ring.discard();
    EXPECT_TRUE(ring.empty());
    uint8_t byte;
    EXPECT_FALSE(ring.pop(&byte));
    EXPECT_TRUE(ring.push(3));
    ASSERT_TRUE(ring.pop(&byte));
    EXPECT_EQ(byte, 3);
}

TEST(ByteRing, MatchesAQueueThroughRandomPushesAndPopsAcrossManyWraps) {
    static ByteRing<128> large;  // the lab board's receive ring: the index mask is 0x7F
    static ByteRing<2> smallest;
    std::deque<uint8_t> largeModel, smallModel;
    std::mt19937 rng(12);
    std::bernoulli_distribution pushing(0.55);
    for (int i = 0; i < 100000; ++i) {
        const uint8_t value = static_cast<uint8_t>(i * 31 + 7);
        if (pushing(rng)) {
            EXPECT_EQ(large.push(value), largeModel.size() < 127);
            if (largeModel.size() < 127) largeModel.push_back(value);
            EXPECT_EQ(smallest.push(value), smallModel.empty());
            if (smallModel.empty()) smallModel.push_back(value);
        } else {
            uint8_t a = 0, b = 0;
            ASSERT_EQ(large.pop(&a), !largeModel.empty()) << i;
            if (!largeModel.empty()) {
                ASSERT_EQ(a, largeModel.front()) << i;
                largeModel.pop_front();
            }
            ASSERT_EQ(smallest.pop(&b), !smallModel.empty()) << i;
            if (!smallModel.empty()) {
                ASSERT_EQ(b, smallModel.front()) << i;
                smallModel.pop_front();
            }
        }
        ASSERT_EQ(large.empty(), largeModel.empty());
    }
}

}  // namespace

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The probability that byte corruption of one frame passes its check, from
// the check's linearity: a pattern of damaged bytes e passes iff its syndrome
// (the CRC of e over the covered bytes with the initial value's share taken
// out, XOR e's bytes in the CRC field) is zero. Two damaged bytes are counted
// exactly (which pairs of single-byte syndromes coincide); three or more pass
// with 2^-width, the share of a random pattern. With both checks the syndrome
// is the 48 bits of the CRC-16's and the CRC-32's; the width 48 rests on the
// two generators being coprime, which generatorsAreCoprime() computes. The header and length checks
// the decoder adds are applied per damaged position: a changed length byte is
// always refused, a changed first byte keeps the version 63 times in 254, a
// changed flags byte stays valid 8 times in 254. Damage to COBS code bytes and
// delimiters changes the frame's structure and is left out (docs/protocol.md
// bounds it).
#include <map>
#include <vector>

#include "core/protocol/wire.h"

class FrameCheckAnalysis {
public:
    explicit FrameCheckAnalysis(crawlerlab::core::protocol::FrameCheck check) : check_(check) {}

    /** P(the decoder accepts this body damaged) when each wire byte is corrupted with probability p. */
    double undetectedProbability(const uint8_t* body, size_t length, double p);

    /**
     * Whether the CRC-16's and the CRC-32's generator polynomials (0x11021 and 0x104C11DB7) have no common factor
     * over GF(2): then an error the CRC-32 misses is one the CRC-16 sees unless the product divides it too.
     */
    static bool generatorsAreCoprime();

    /** gcd of two polynomials over GF(2) (bit i = the coefficient of x^i). */
    static uint64_t gcdGf2(uint64_t a, uint64_t b);

    /** The largest per-frame probability seen so far. */
    double worstSeen() const { return worst_; }

private:
    /** shared[i][j], i < j: how many single-byte syndromes positions i and j have in common (for a body length). */
    const std::vector<std::vector<uint16_t>>& sharedSyndromes(size_t length);
    uint64_t syndrome(size_t length, size_t position, uint8_t value) const;

    crawlerlab::core::protocol::FrameCheck check_;
    std::map<size_t, std::vector<std::vector<uint16_t>>> shared_;
    double worst_ = 0;
};

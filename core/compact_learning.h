// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Algorithm 1 and Q-learning in the robot's compact form: the same methods as
// online_value_iteration.h and q_learning.h, but sized for the ATmega32's
// 2 KB of SRAM. delta(s, a) is computed from row and column (the crawler's
// grid with blocked joint limits) instead of being stored; rewards are int16
// encoder counts, V is int32 Q16.16 and Q int16 with 6 fraction bits; gamma,
// epsilon and alpha are Q1.15 as on the wire (docs/protocol.md). A 5x5 grid
// needs 300 bytes for R and V instead of 1 KB of floats and StateIds. No
// floating point anywhere, so a sweep is integer arithmetic on 16x16 products.
#include "core/rng.h"

namespace crawlerlab {
namespace core {

/** The robot's grid: rows x cols joint positions, actions blocked at the joint limits. */
/** The widest grid the compact learners take: the sweep keeps three rows of gamma V on the stack. */
const uint8_t kCompactMaxCols = 10;

struct CompactGrid {
    uint8_t rows;
    uint8_t cols;

    uint16_t states() const { return static_cast<uint16_t>(rows) * cols; }
};

const int16_t kCompactNoState = -1;

/** delta(s, a): the cell one action away, or kCompactNoState at a joint limit. */
int16_t compactNext(const CompactGrid& grid, uint16_t s, int action);

/** The actions of `s` that stay within the joint limits. */
ActionMask compactAvailable(const CompactGrid& grid, uint16_t s);

/** Q16.16 one, and the Q1.15 range of a uniform draw for epsilon. */
const int32_t kFixedOne = 65536;
const uint32_t kQ15Range = 32768;

/** Own limits: avr-libc's <stdint.h> hides INT32_MIN from C++ without __STDC_LIMIT_MACROS. */
const int32_t kInt32Min = -2147483647 - 1;
const int32_t kInt32Max = 2147483647;
const int16_t kInt16Min = -32768;
const int16_t kInt16Max = 32767;

/** Fraction bits of the compact Q table: Q(s,a) = q / 64, range +-512 counts. */
const int kQFractionBits = 6;

/**
 * floor(v * q / 32768) for q in Q1.15 (0..0x8000), exact. On the AVR a hand-scheduled 32 x 16 multiply from
 * eight 8 x 8 hardware MULs (about 50 cycles, inlinable); elsewhere, and as the reference, two 16 x 16 -> 32 bit
 * products (avr-gcc 5.4 calls __mulhisi3 / __umulhisi3 for those, and __mulsi3 when it loses the widening).
 */
inline int32_t mulQ15Portable(int32_t v, uint16_t q) {
    if (q >= 0x8000) return v;  // 1.0 (q above it is not a Q1.15 value the wire allows)
    // v = hi * 2^16 + lo with hi signed and lo unsigned, so v q / 2^15 = 2 hi q + lo q / 2^15, and only the
    // second term needs flooring. q < 2^15 fits an int16, so both products are plain 16 x 16 -> 32 bit ones.
    const int16_t hi = static_cast<int16_t>(v >> 16);
    const uint16_t lo = static_cast<uint16_t>(v);
    const int32_t high = static_cast<int32_t>(hi) * static_cast<int16_t>(q);
    const uint32_t low = static_cast<uint32_t>(lo) * q;  // < 2^31, so low << 1 fits: >> 16 is a byte move
    return high * 2 + static_cast<int32_t>((low << 1) >> 16);
}

inline int32_t mulQ15(int32_t v, uint16_t q) {
#if defined(__AVR__) && defined(__AVR_HAVE_MUL__)
    if (q >= 0x8000) return v;
    // floor(v q / 2^15) = bytes 2..5 of the 48-bit product v * 2q (2q < 2^16). v is multiplied as unsigned,
    // then 2q * 2^32 taken off when v is negative (v = u - 2^32). Byte 0 of the product is dropped, byte 1 kept
    // only for its carry into byte 2. r1 is the MUL result, so the zero is a register of our own.
    const uint16_t q2 = static_cast<uint16_t>(q << 1);
    int32_t result;
    uint8_t carryByte, zero;
    asm("clr %[z]\n\t"
        "mul %B[v], %B[q]\n\t"
        "movw %A[r], r0\n\t"  // bytes 2, 3
        "mul %D[v], %B[q]\n\t"
        "movw %C[r], r0\n\t"  // bytes 4, 5
        "mul %A[v], %A[q]\n\t"
        "mov %[c], r1\n\t"  // byte 1
        "mul %C[v], %A[q]\n\t"  // bytes 2, 3
        "add %A[r], r0\n\t"
        "adc %B[r], r1\n\t"
        "adc %C[r], %[z]\n\t"
        "adc %D[r], %[z]\n\t"
        "mul %A[v], %B[q]\n\t"  // bytes 1, 2
        "add %[c], r0\n\t"
        "adc %A[r], r1\n\t"
        "adc %B[r], %[z]\n\t"
        "adc %C[r], %[z]\n\t"
        "adc %D[r], %[z]\n\t"
        "mul %B[v], %A[q]\n\t"  // bytes 1, 2
        "add %[c], r0\n\t"
        "adc %A[r], r1\n\t"
        "adc %B[r], %[z]\n\t"
        "adc %C[r], %[z]\n\t"
        "adc %D[r], %[z]\n\t"
        "mul %C[v], %B[q]\n\t"  // bytes 3, 4
        "add %B[r], r0\n\t"
        "adc %C[r], r1\n\t"
        "adc %D[r], %[z]\n\t"
        "mul %D[v], %A[q]\n\t"  // bytes 3, 4
        "add %B[r], r0\n\t"
        "adc %C[r], r1\n\t"
        "adc %D[r], %[z]\n\t"
        "sbrs %D[v], 7\n\t"
        "rjmp 1f\n\t"
        "sub %C[r], %A[q]\n\t"  // v < 0: minus 2q * 2^32
        "sbc %D[r], %B[q]\n\t"
        "1: clr __zero_reg__"
        : [r] "=&r"(result), [c] "=&r"(carryByte), [z] "=&r"(zero)
        : [v] "r"(v), [q] "r"(q2));
    return result;
#else
    return mulQ15Portable(v, q);
#endif
}

/** a + b, saturated to the int32 range. */
inline int32_t addSaturated(int32_t a, int32_t b) {
    const int32_t sum = static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
    // Overflow happened iff both operands have the same sign and the sum the other one.
    if (((a ^ sum) & (b ^ sum)) < 0) return a < 0 ? kInt32Min : kInt32Max;
    return sum;
}

/**
 * Epsilon-greedy on the action values `q` (any fixed-point scale) among `available`: with probability
 * epsilon (Q1.15) a uniformly random available action, else a greedy one with ties broken at random.
 * Always draws one number first, as epsilonGreedyAction() does. -1 when nothing is available.
 */
int compactEpsilonGreedy(const int32_t q[kActionCount], ActionMask available, uint16_t epsilonQ15, Rng& rng);

/**
 * Algorithm 1 ("value iteration on robot") over caller-owned tables: `rewards` (states * 4 int16 counts,
 * index s * 4 + a) and `values` (states, Q16.16).
 */
class CompactValueIteration {
public:
    CompactValueIteration(CompactGrid grid, int16_t* rewards, int32_t* values)
        : grid_(grid), rewards_(rewards), values_(values), gammaValues_(nullptr), gammaOfCache_(0),
          cacheValid_(false) {}

    /**
     * Optional: `table` (states int32) holds gamma V(s) for every state between sweeps, so a sweep multiplies
     * once per state (its new value) instead of about twice with the rolling rows. 4 bytes per state, which a
     * 5x5 robot can spare and a 10x10 one cannot. nullptr goes back to the rolling rows.
     */
    void useGammaValues(int32_t* table) {
        gammaValues_ = table;
        cacheValid_ = false;
    }

    /**
     * Call after writing V other than through this class (a table write, a cleared table): the next sweep
     * recomputes gamma V. A change of gamma is noticed by the sweep itself.
     */
    void invalidateGammaValues() { cacheValid_ = false; }

    /** Lines 1-2: V = 0, r = 0. */
    void reset();

    /** r(s, a) + gamma V(delta(s, a)) in Q16.16 for every action; returns the available ones. */
    ActionMask actionValues(uint16_t s, uint16_t gammaQ15, int32_t q[kActionCount]) const;

    /** Lines 5-10: epsilon-greedy on r(s,a) + gamma V(delta(s,a)). */
    int act(uint16_t s, uint16_t gammaQ15, uint16_t epsilonQ15, Rng& rng) const;

    /** Lines 12-16: store r(s,a), then one in-place sweep. */
    void learn(uint16_t s, int action, int16_t reward, uint16_t gammaQ15);

    /**
     * One in-place sweep over all states in index order (V(s) = max_a r(s,a) + gamma V(delta(s,a))); returns
     * the largest change of a value (Q16.16).
     */
    int32_t sweep(uint16_t gammaQ15);

    /**
     * sweep() with the gamma V table (useGammaValues) or with two rolling rows of gamma V on the stack. Its
     * own entry points so that a build which knows its choice at compile time links only one of them.
     */
    int32_t sweepCached(uint16_t gammaQ15);
    int32_t sweepRollingRows(uint16_t gammaQ15);

    const CompactGrid& grid() const { return grid_; }

private:
    CompactGrid grid_;
    int16_t* rewards_;
    int32_t* values_;
    int32_t* gammaValues_;
    uint16_t gammaOfCache_;
    bool cacheValid_;
};

/** Q-learning (Watkins 1989) on a caller-owned int16 table (states * 4, Q = q / 2^kQFractionBits). */
class CompactQLearning {
public:
    CompactQLearning(CompactGrid grid, int16_t* q) : grid_(grid), q_(q) {}

    void reset();

    int act(uint16_t s, uint16_t epsilonQ15, Rng& rng) const;

    /** Q(s,a) += alpha (r + gamma max_a' Q(s',a') - Q(s,a)), saturated to int16. */
    void learn(uint16_t s, int action, int16_t reward, uint16_t next, uint16_t alphaQ15, uint16_t gammaQ15);

    /** max over the available actions of Q(s, .), in the table's scale. */
    int32_t stateValue(uint16_t s) const;

private:
    CompactGrid grid_;
    int16_t* q_;
};

}  // namespace core
}  // namespace crawlerlab

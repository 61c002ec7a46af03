// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's exploration in fixed point: the paper's epsilon-greedy, or the scale-free counter rule of
// core/exploration.h (ExplorationRule::RangeCounter with c 2, rho 0.1 and TieBreak::RepeatLast), over one byte
// per (s, a) that also keeps the running mean of r(s,a), so that a noisy encoder count does not replace what
// the pair has paid so far. Rewards are encoder counts, action values Q16.16 as in core/compact_learning.h.
#include "core/compact_learning.h"
#include "core/reward_range.h"

namespace crawlerlab {
namespace core {

/** The exploration rules the robot has (the wire's protocol::Exploration uses the same numbers). */
enum class CompactRule : uint8_t { EpsilonGreedy = 0, Counter = 1 };

/**
 * The unit of the rule while every reward was 0, in counts: any value keeps the rule scale-free (reward_range.h);
 * 16 rather than 1 so that rho times it is not rounded away in whole counts.
 */
const int32_t kCompactPlaceholderUnit = 16;

/** Visits n(s,a) saturate here: 4 bits, and a running mean over the last 15 or so moves. */
const uint8_t kCompactMaxVisits = 15;

/**
 * c / sqrt(1 + n) / 2 in Q1.15 for n = 0..15, c = 2: the bonus is mulQ15(u * 2^17, entry), u in counts, in
 * Q16.16 (tests check the table against sqrt).
 */
uint16_t compactBonusFactor(uint8_t visits);

class CompactExplorer {
public:
    /** `memory` holds states * 4 bytes, the caller's: visits in the high nibble, the mean's remainder in the low. */
    CompactExplorer(CompactGrid grid, uint8_t* memory) : grid_(grid), memory_(memory), last_(-1) {}

    /** Nothing visited, the reward range empty, no previous action. */
    void reset();

    /**
     * The action for `s` with action values `q` (any fixed-point scale, Q16.16 for the bonus to be in counts):
     * epsilon-greedy with `epsilonQ15`, or the counter rule. -1 when nothing is available.
     */
    int choose(CompactRule rule, const int32_t q[kActionCount], ActionMask available, uint16_t s, uint16_t epsilonQ15,
               Rng& rng) const;

    struct Observation {
        int16_t reward;    ///< what r(s,a) becomes: the running mean of the pair's counts, rounded
        bool unitChanged;  ///< the reward range widened
        bool wasEmpty;     ///< every reward before this one was 0 (the unit was the placeholder)
    };

    /**
     * One move's count on (s, a): widens the range, counts the visit and updates the running mean of r(s,a)
     * (exactly the count at the first visit). `current` is r(s,a) as stored now.
     */
    Observation observe(uint16_t s, int action, int16_t count, int16_t current);

    /**
     * After a table write or an EEPROM load: every pair counts as visited once, its mean the stored reward, and
     * the range holds the stored `rewards` (states * 4; null for a Q table, which says nothing about rewards).
     */
    void markAllVisited(const int16_t* rewards);

    uint8_t visits(uint16_t s, int action) const {
        return static_cast<uint8_t>(memory_[s * kActionCount + action] >> 4);
    }
    /** The range's unit in counts (the placeholder while it is empty), at most 16382 (|r| <= 8191 in the sweep). */
    int32_t unit() const;
    bool rangeEmpty() const { return range_.empty(); }
    /** rho u, rounded to whole counts: r(s,a) of a pair never tried under the counter rule. */
    int16_t optimism() const;
    int lastAction() const { return last_; }

private:
    CompactGrid grid_;
    uint8_t* memory_;
    RewardRangeOf<int32_t> range_;
    int8_t last_;
};

}  // namespace core
}  // namespace crawlerlab

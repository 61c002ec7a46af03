// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's learner: Algorithm 1 or Q-learning from core/compact_learning.h
// over static tables, its parameters, the tables' wire form (docs/protocol.md,
// "Tables") and their copy in the EEPROM. R and V (Algorithm 1) share their
// RAM with Q (Q-learning): only one algorithm runs at a time, and a 10x10 grid
// could not hold both in 2 KB. Switching the algorithm starts it afresh.
#include "core/compact_exploration.h"
#include "core/compact_learning.h"
#include "core/protocol/messages.h"
#include "firmware/app/config.h"

namespace crawlerlab {
namespace firmware {

struct LearnerParameters {
    uint16_t gamma;  ///< Q1.15
    uint16_t epsilon;
    uint16_t alpha;
    uint8_t algorithm;    ///< core::protocol::Algorithm
    uint8_t exploration;  ///< core::CompactRule (= core::protocol::Exploration)
};

/**
 * Whether this image has the scale-free counter rule and the running mean of r(s,a): one byte per (s, a) of
 * RAM (100 bytes at 5x5). A 10x10 ATmega32 image has no 400 bytes to spare (docs/performance.md, "Firmware"):
 * it announces no CapExploration and explores epsilon-greedy, storing the last count as the paper's robot did.
 * A build for a larger MCU may set CRAWLER_COUNTER_EXPLORATION to 1.
 */
#ifndef CRAWLER_COUNTER_EXPLORATION
#define CRAWLER_COUNTER_EXPLORATION (CRAWLER_GRID_ROWS * CRAWLER_GRID_COLS <= 49)
#endif
const bool kCounterExploration = CRAWLER_COUNTER_EXPLORATION;

/**
 * Whether the sweep keeps gamma V in a table of its own (4 bytes per state, core::CompactValueIteration::
 * useGammaValues): about a third of a 5x5 sweep's cycles for 100 bytes, but a 10x10 grid has no 400 bytes to spare.
 */
const bool kGammaValueTable = kStates <= 49;

/** EEPROM layout: a header at 0, the saved table after it (docs/hardware.md, "EEPROM"). */
const uint16_t kEepromHeaderSize = 16;
const uint16_t kSavedTableBytes = kStates * 4 * sizeof(int16_t);  // R or Q, whichever algorithm runs

class Learner {
public:
    Learner();

    /**
     * Lines 1-2 of Algorithm 1 (V = 0, r = 0), or Q = 0; the step count restarts. Under the counter rule a pair
     * not yet tried starts at its optimism instead (core/compact_exploration.h), and nothing counts as visited.
     */
    void resetTables();

    /** The action for state `s`: the exploration rule on the algorithm's action values. */
    int act(uint16_t s, core::Rng& rng) const;

    /**
     * Learns from one step's count: stores r(s,a) (its running mean with the counter rule's memory, else the
     * count itself) and sweeps once, or the Q-learning update.
     */
    void learn(uint16_t s, int action, int16_t reward, uint16_t next);

    void setAlgorithm(core::protocol::Algorithm algorithm);
    /** The exploration rule; false (nothing changed) for the counter rule in an image without it. */
    bool setExploration(core::CompactRule rule);
    core::CompactRule exploration() const { return static_cast<core::CompactRule>(parameters_.exploration); }
    /** After a committed table write: the written pairs count as tried (TableWriter). */
    void tableWritten(uint8_t table);
    core::protocol::Algorithm algorithm() const {
        return static_cast<core::protocol::Algorithm>(parameters_.algorithm);
    }
    LearnerParameters& parameters() { return parameters_; }
    const LearnerParameters& parameters() const { return parameters_; }

    /** Whether `table` exists under the current algorithm (R and V for Algorithm 1, Q for Q-learning). */
    bool hasTable(uint8_t table) const;
    /** Elements of a table (R and Q: states * 4, V: states). */
    static uint16_t tableSize(uint8_t table);
    /** Writes element `i` of `table` in its little-endian wire encoding; returns its size in bytes. */
    uint8_t readElement(uint8_t table, uint16_t i, uint8_t* out) const;
    /** Stores one element given in its wire encoding (Q16.16 values are rounded to the table's scale). */
    void writeElement(uint8_t table, uint16_t i, const uint8_t* in);

    /** Keeps parameters and the learned table across power-off; V is recomputed from R at load. */
    void save() const;
    /** Restores a save of this grid size; false (and nothing changed) when there is none. */
    bool load();

    /** One sweep, for measuring its cycles (hal_mark around it) and for recomputing V after a load. */
    int32_t sweep();

    const int16_t* rewards() const { return tables_.vi.rewards; }
    const int32_t* values() const { return tables_.vi.values; }
    const int16_t* qTable() const { return tables_.q; }
    /** The tables' storage (the layout RobotProbe documents). */
    const void* tables() const { return &tables_; }
    const core::CompactExplorer& explorer() const { return explorer_; }

private:
    /** r(s,a) (Algorithm 1) or Q(s,a) of every pair not yet tried, from the rule's optimism or 0. */
    void writeUnvisited();
    /** The counter rule's reaction to a wider reward range (Observation::unitChanged). */
    void rescale(bool wasEmpty, int32_t unitBefore);

    union Tables {
        struct {
            int16_t rewards[kStates * 4];  ///< encoder counts, index s * 4 + a
            int32_t values[kStates];       ///< Q16.16
            int32_t gammaValues[kGammaValueTable ? kStates : 1];  ///< gamma V, kept in step with V by the sweep
        } vi;
        int16_t q[kStates * 4];  ///< Q / 2^kQFractionBits
    };
    Tables tables_;
    uint8_t visits_[kCounterExploration ? kStates * 4 : 1];  ///< core::CompactExplorer's memory
    LearnerParameters parameters_;
    core::CompactExplorer explorer_;
    core::CompactValueIteration valueIteration_;
    core::CompactQLearning qLearning_;
};

}  // namespace firmware
}  // namespace crawlerlab

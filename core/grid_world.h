// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The grid model of world format v1 (docs/world-format.md) and its exact
// transition rule. The world is a view: the caller owns every array.
#include "core/types.h"

namespace crawlerlab {
namespace core {

enum class CellKind : uint8_t { Free = 0, Wall = 1, Start = 2, Terminal = 3, Cliff = 4 };

/** What a move off the grid or into a wall does. */
enum class EdgeRule : uint8_t {
    Block,  ///< the move is not an action of that state (the crawler's joint limits)
    Bounce  ///< the move is allowed and the agent stays in place
};

/** Every action taken in `from` moves to `to` and pays `reward`. */
struct Jump {
    StateId from;
    StateId to;
    Value reward;
};

/**
 * A grid world as views of caller-owned arrays. Optional arrays may be null:
 * `cells` (all free), `rewards` (all zero), `arrive` (all zero), `jumps`,
 * `wind` (no wind).
 */
struct GridWorld {
    int32_t rows;
    int32_t cols;
    const CellKind* cells;  ///< rows*cols
    const Value* rewards;   ///< rows*cols*4, R(s,a) at [s*4 + a]
    const Value* arrive;    ///< rows*cols, reward for arriving in a cell
    const Jump* jumps;
    int32_t jumpCount;
    const int8_t* wind;  ///< cols, cells pushed up after a move out of that column
    Value slip;          ///< probability of going perpendicular instead (half each way)
    EdgeRule edges;
    StateId start;
};

/** One possible result of taking an action. */
struct Outcome {
    StateId next;
    Value probability;
    Value reward;
};

/** An action has at most three outcomes: intended, and the two slips. */
const int kMaxOutcomes = 3;

enum class WorldError : uint8_t { None, BadSize, BadStart, StartIsWall, BadSlip, BadJump, BadWind };

/** Checks the structural invariants the algorithms rely on. */
WorldError validateWorld(const GridWorld& world);

inline StateId stateCount(const GridWorld& world) { return world.rows * world.cols; }

inline int32_t rowOf(const GridWorld& world, StateId s) { return s / world.cols; }

inline int32_t colOf(const GridWorld& world, StateId s) { return s % world.cols; }

inline CellKind cellKind(const GridWorld& world, StateId s) {
    return world.cells ? world.cells[s] : CellKind::Free;
}

inline bool isWall(const GridWorld& world, StateId s) { return cellKind(world, s) == CellKind::Wall; }

inline bool isTerminal(const GridWorld& world, StateId s) {
    return cellKind(world, s) == CellKind::Terminal;
}

inline Value tableReward(const GridWorld& world, StateId s, int action) {
    return world.rewards ? world.rewards[s * kActionCount + action] : 0;
}

inline Value arrivalReward(const GridWorld& world, StateId s) {
    return world.arrive ? world.arrive[s] : 0;
}

/** The jump leaving `s`, or null. */
const Jump* jumpFrom(const GridWorld& world, StateId s);

/**
 * The cell next to `s` in direction `action`, or kNoState when that is off
 * the grid or a wall (before slip, wind and cliffs).
 */
StateId neighbour(const GridWorld& world, StateId s, int action);

/** The actions available in `s` (rule 1 and 2 of the transition rule). */
ActionMask availableActions(const GridWorld& world, StateId s);

/**
 * The outcomes of taking `action` in `s`, written to `out`. Returns how many
 * (0 when the action is not available). Outcomes landing in the same state
 * are merged, so on a slippery world the probabilities of `out` sum to 1.
 */
int transitionOutcomes(const GridWorld& world, StateId s, int action, Outcome out[kMaxOutcomes]);

/**
 * The outcome when the move goes the intended way (probability 1 - slip):
 * Algorithm 1's deterministic successor delta(s, a), with wind and cliffs.
 * `next` is kNoState when the action is not available.
 */
Outcome intendedOutcome(const GridWorld& world, StateId s, int action);

/** True when no transition is random and no cell needs wind, jumps or cliffs. */
bool isPlainDeterministic(const GridWorld& world);

}  // namespace core
}  // namespace crawlerlab

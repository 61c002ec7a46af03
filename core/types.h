// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Basic vocabulary of the freestanding core. No C++ standard library here:
// this header also compiles with avr-g++ 5.4 for the ATmega32.
#include <stddef.h>
#include <stdint.h>

namespace crawlerlab {
namespace core {

/** Values and rewards. `float` everywhere: `double` is 32-bit on AVR anyway. */
typedef float Value;

/** A cell index, `row * cols + col`. Signed so that -1 can mean "none". */
typedef int32_t StateId;

const StateId kNoState = -1;

/** The four moves of the two joints (the paper's left, right, up, down). */
enum Action : uint8_t { Up = 0, Down = 1, Left = 2, Right = 3 };

const int kActionCount = 4;

/** One bit per action, bit `a` for action `a`. */
typedef uint8_t ActionMask;

inline ActionMask actionBit(int action) { return static_cast<ActionMask>(1u << action); }

inline bool hasAction(ActionMask mask, int action) { return (mask >> action) & 1u; }

int actionCount(ActionMask mask);

/**
 * The documented tie rule for deterministic choices: the first action in the
 * order up, down, left, right. Returns -1 for an empty mask.
 */
int firstAction(ActionMask mask);

/** "up", "down", "left", "right"; "none" for anything else. */
const char* actionName(int action);

/** Parses an action name; returns -1 if it is not one. */
int actionFromName(const char* name);

/** Row and column deltas of an action (row 0 is the top). Inline: every grid step uses them. */
inline int actionRowDelta(int action) { return action == Up ? -1 : action == Down ? 1 : 0; }
inline int actionColDelta(int action) { return action == Left ? -1 : action == Right ? 1 : 0; }

/** The two actions perpendicular to `action` (where a slip goes). */
void perpendicularActions(int action, int out[2]);

inline bool isFiniteValue(Value v) { return v == v && v - v == 0; }

inline Value absValue(Value v) { return v < 0 ? -v : v; }

inline Value maxValue(Value a, Value b) { return a > b ? a : b; }

inline Value minValue(Value a, Value b) { return a < b ? a : b; }

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The interior of an open grid (no walls, no terminals, no slip, wind, jumps,
// cliffs or arrival rewards) in a synchronous optimal sweep: every interior
// cell has all four moves, so a row is a straight loop the compiler
// vectorises. Used by sweep(); its results equal sweepReference() bit for bit.
#include "core/value_iteration.h"

namespace crawlerlab {
namespace core {
namespace detail {

/** Running extremes of one sweep, kept as integer keys of the float bits so the loop vectorises. */
struct InteriorTally {
    uint32_t largest = 0;  ///< bits of max |V_k|
    int32_t lowest = 0x7fffffff, highest = -0x7fffffff - 1;  ///< order keys of min and max of V_k - V_{k-1}
    bool any = false;
};

/** Cells 1 .. cols-2 of one row; `reward`, `from` and `to` point at the row's first cell. */
void sweepInteriorRow(const Value* reward, const Value* from, Value* to, int32_t cols, Value gamma,
                      InteriorTally& tally);

/** The tally as minimum, maximum of the differences and max |V|. */
void interiorExtremes(const InteriorTally& tally, Value* lowest, Value* highest, Value* largest);

}  // namespace detail
}  // namespace core
}  // namespace crawlerlab

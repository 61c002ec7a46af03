// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/open_grid_sweep.h"

namespace crawlerlab {
namespace core {
namespace detail {

namespace {
inline uint32_t bitsOf(Value v) {
    uint32_t b;
    __builtin_memcpy(&b, &v, sizeof b);
    return b;
}

inline Value valueOf(uint32_t b) {
    Value v;
    __builtin_memcpy(&v, &b, sizeof v);
    return v;
}

// A signed key whose integer order is the float order (for non-NaN values):
// integer min/max reductions vectorise without -ffast-math, float ones do not.
inline int32_t orderKey(uint32_t b) {
    const int32_t k = static_cast<int32_t>(b);
    return k ^ ((k >> 31) & 0x7fffffff);
}

inline Value keyValue(int32_t k) { return valueOf(static_cast<uint32_t>(k ^ ((k >> 31) & 0x7fffffff))); }
}  // namespace

// On x86-64 an AVX2 clone is chosen at load time (an ifunc): it handles eight
// cells per step instead of four. Elsewhere (and on the AVR) one plain version.
#if defined(__x86_64__) && defined(__ELF__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void sweepInteriorRow(const Value* __restrict reward, const Value* __restrict from, Value* __restrict to,
                      int32_t cols, Value gamma, InteriorTally& tally) {
    uint32_t largest = tally.largest;
    int32_t lowest = tally.lowest, highest = tally.highest;
    for (int32_t c = 1; c < cols - 1; ++c) {
        const Value* r = reward + c * kActionCount;
        // `q > best ? q : best` is exactly what maxps computes, so the result
        // equals the scalar sweep's `if (q > best) best = q` bit for bit.
        Value best = r[Up] + gamma * from[c - cols];
        Value q = r[Down] + gamma * from[c + cols];
        best = q > best ? q : best;
        q = r[Left] + gamma * from[c - 1];
        best = q > best ? q : best;
        q = r[Right] + gamma * from[c + 1];
        best = q > best ? q : best;
        to[c] = best;
        const uint32_t magnitude = bitsOf(best) & 0x7fffffffu;
        largest = largest > magnitude ? largest : magnitude;
        const int32_t key = orderKey(bitsOf(best - from[c]));
        lowest = lowest < key ? lowest : key;
        highest = highest > key ? highest : key;
    }
    tally.largest = largest;
    tally.lowest = lowest;
    tally.highest = highest;
    tally.any = tally.any || cols > 2;
}

void interiorExtremes(const InteriorTally& tally, Value* lowest, Value* highest, Value* largest) {
    *lowest = keyValue(tally.lowest);
    *highest = keyValue(tally.highest);
    *largest = valueOf(tally.largest);
}

}  // namespace detail
}  // namespace core
}  // namespace crawlerlab

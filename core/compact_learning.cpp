// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/compact_learning.h"

namespace crawlerlab {
namespace core {

int16_t compactNext(const CompactGrid& grid, uint16_t s, int action) {
    const uint8_t row = static_cast<uint8_t>(s / grid.cols);
    const uint8_t col = static_cast<uint8_t>(s - static_cast<uint16_t>(row) * grid.cols);
    switch (action) {
    case Up: return row > 0 ? static_cast<int16_t>(s - grid.cols) : kCompactNoState;
    case Down: return row + 1 < grid.rows ? static_cast<int16_t>(s + grid.cols) : kCompactNoState;
    case Left: return col > 0 ? static_cast<int16_t>(s - 1) : kCompactNoState;
    case Right: return col + 1 < grid.cols ? static_cast<int16_t>(s + 1) : kCompactNoState;
    default: return kCompactNoState;
    }
}

ActionMask compactAvailable(const CompactGrid& grid, uint16_t s) {
    ActionMask mask = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (compactNext(grid, s, a) != kCompactNoState) mask |= actionBit(a);
    return mask;
}

int compactEpsilonGreedy(const int32_t q[kActionCount], ActionMask available, uint16_t epsilonQ15, Rng& rng) {
    if (available == 0) return -1;
    const uint32_t draw = rng.below(kQ15Range);
    if (draw < epsilonQ15) return rng.pickAction(available);
    ActionMask best = 0;
    int32_t bestValue = 0;
    for (int a = 0; a < kActionCount; ++a) {
        if (!hasAction(available, a)) continue;
        if (best == 0 || q[a] > bestValue) {
            best = actionBit(a);
            bestValue = q[a];
        } else if (q[a] == bestValue) {
            best |= actionBit(a);
        }
    }
    return actionCount(best) == 1 ? firstAction(best) : rng.pickAction(best);
}

namespace {
// |V| stays below 2^29 and |r| below 2^13 counts, so r * 2^16 + gamma V never leaves the int32 range: the
// sweep adds without per-action saturation and clamps once per state.
const int32_t kValueLimit = int32_t(1) << 29;

// mulQ15 out of line, for all but the cached sweep's loop: inlined into the rolling rows' loop avr-gcc 5.4 runs
// out of registers and spills (and with the portable mulQ15 loses the 16 x 16 -> 32 bit widening and calls
// __mulsi3), and every inlined copy of the AVR multiply costs 90 bytes of flash. The cached sweep's loop has
// fewer values live and inlines it.
__attribute__((noinline)) int32_t gammaTimes(int32_t v, uint16_t gammaQ15) { return mulQ15(v, gammaQ15); }

inline int32_t clampValue(int32_t v) { return v > kValueLimit ? kValueLimit : v < -kValueLimit ? -kValueLimit : v; }

// r * 2^16 as a 16-bit shift (byte moves): avr-gcc 5.4 turns the multiply into a __mulsi3 call (~100 cycles).
inline int32_t rewardFixed(int16_t r) {
    const int16_t limited = r > 8191 ? 8191 : r < -8191 ? -8191 : r;
    return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint16_t>(limited)) << 16);
}
}  // namespace

void CompactValueIteration::reset() {
    cacheValid_ = false;
    const uint16_t n = grid_.states();
    for (uint16_t s = 0; s < n; ++s) {
        values_[s] = 0;
        for (int a = 0; a < kActionCount; ++a) rewards_[s * kActionCount + a] = 0;
    }
}

ActionMask CompactValueIteration::actionValues(uint16_t s, uint16_t gammaQ15, int32_t q[kActionCount]) const {
    ActionMask available = 0;
    for (int a = 0; a < kActionCount; ++a) {
        const int16_t next = compactNext(grid_, s, a);
        q[a] = 0;
        if (next == kCompactNoState) continue;
        available |= actionBit(a);
        q[a] = addSaturated(static_cast<int32_t>(rewards_[s * kActionCount + a]) * kFixedOne,
                            gammaTimes(values_[next], gammaQ15));
    }
    return available;
}

int CompactValueIteration::act(uint16_t s, uint16_t gammaQ15, uint16_t epsilonQ15, Rng& rng) const {
    int32_t q[kActionCount];
    const ActionMask available = actionValues(s, gammaQ15, q);
    return compactEpsilonGreedy(q, available, epsilonQ15, rng);
}

void CompactValueIteration::learn(uint16_t s, int action, int16_t reward, uint16_t gammaQ15) {
    rewards_[s * kActionCount + action] = reward;
    sweep(gammaQ15);
}


int32_t CompactValueIteration::sweep(uint16_t gammaQ15) {
    return gammaValues_ ? sweepCached(gammaQ15) : sweepRollingRows(gammaQ15);
}

int32_t CompactValueIteration::sweepCached(uint16_t gammaQ15) {
    const uint16_t n = grid_.states();
    if (!cacheValid_ || gammaOfCache_ != gammaQ15) {
        for (uint16_t s = 0; s < n; ++s) gammaValues_[s] = gammaTimes(values_[s], gammaQ15);
        gammaOfCache_ = gammaQ15;
        cacheValid_ = true;
    }
    // The same in-place sweep as the rolling rows, reading gamma V(s') from the table: the neighbours before s
    // in index order already hold their new values, those after it their old ones. Pointers walk along with s
    // (indexing would recompute s * 4 and s * 2 per access), and the row's neighbours are cols entries away.
    const uint8_t rows = grid_.rows, cols = grid_.cols;
    const int16_t* r = rewards_;
    int32_t* v = values_;
    int32_t* g = gammaValues_;
    int32_t residual = 0;
    for (uint8_t row = 0; row < rows; ++row) {
        const bool hasAbove = row > 0, hasBelow = row + 1 < rows;
        for (uint8_t col = 0; col < cols; ++col, r += kActionCount, ++v, ++g) {
            int32_t best = kInt32Min;
            if (hasAbove) best = rewardFixed(r[Up]) + g[-static_cast<int16_t>(cols)];
            if (hasBelow) {
                const int32_t q = rewardFixed(r[Down]) + g[cols];
                if (q > best) best = q;
            }
            if (col > 0) {
                const int32_t q = rewardFixed(r[Left]) + g[-1];
                if (q > best) best = q;
            }
            if (col + 1 < cols) {
                const int32_t q = rewardFixed(r[Right]) + g[1];
                if (q > best) best = q;
            }
            if (best == kInt32Min) continue;  // a 1x1 grid: no action at all
            best = clampValue(best);
            const int32_t old = *v;
            const int32_t change = best > old ? best - old : old - best;
            if (change > residual) residual = change;
            *v = best;
            *g = mulQ15(best, gammaQ15);
        }
    }
    return residual;
}

int32_t CompactValueIteration::sweepRollingRows(uint16_t gammaQ15) {
    // gamma V(s') is what every action of a neighbour needs: computed once per value before the state's update
    // and once after it, not once per action. That halves the multiplies, the AVR's dearest operation here. Two
    // rows hold them, not three (the 10x10 image's stack has no 40 bytes to spare): `updated` is this row's
    // new gamma V left of the cell and the row above's from the cell on (Left and Up), `before` this row's old
    // gamma V right of the cell and the row below's up to it (Right, and Down once the cell has read it). Row
    // and column are carried along instead of divided out of s (a 16-bit division costs ~200 cycles).
    const uint8_t rows = grid_.rows, cols = grid_.cols;
    int32_t updated[kCompactMaxCols];
    int32_t before[kCompactMaxCols];
    for (uint8_t c = 0; c < cols; ++c) before[c] = gammaTimes(values_[c], gammaQ15);
    int32_t residual = 0;
    uint16_t s = 0;
    for (uint8_t row = 0; row < rows; ++row) {
        const bool hasAbove = row > 0, hasBelow = row + 1 < rows;
        for (uint8_t col = 0; col < cols; ++col, ++s) {
            const int16_t* r = rewards_ + s * kActionCount;
            int32_t best = kInt32Min;
            if (hasAbove) best = rewardFixed(r[Up]) + updated[col];
            if (hasBelow) {
                before[col] = gammaTimes(values_[s + cols], gammaQ15);  // this row's own is no longer needed
                const int32_t q = rewardFixed(r[Down]) + before[col];
                if (q > best) best = q;
            }
            if (col > 0) {
                const int32_t q = rewardFixed(r[Left]) + updated[col - 1];
                if (q > best) best = q;
            }
            if (col + 1 < cols) {
                const int32_t q = rewardFixed(r[Right]) + before[col + 1];
                if (q > best) best = q;
            }
            if (best == kInt32Min) continue;  // a 1x1 grid: no action at all
            best = clampValue(best);
            const int32_t change = best > values_[s] ? best - values_[s] : values_[s] - best;
            if (change > residual) residual = change;
            values_[s] = best;
            updated[col] = gammaTimes(best, gammaQ15);
        }
    }
    return residual;
}

void CompactQLearning::reset() {
    const uint16_t n = static_cast<uint16_t>(grid_.states() * kActionCount);
    for (uint16_t i = 0; i < n; ++i) q_[i] = 0;
}

int CompactQLearning::act(uint16_t s, uint16_t epsilonQ15, Rng& rng) const {
    int32_t q[kActionCount];
    for (int a = 0; a < kActionCount; ++a) q[a] = q_[s * kActionCount + a];
    return compactEpsilonGreedy(q, compactAvailable(grid_, s), epsilonQ15, rng);
}

int32_t CompactQLearning::stateValue(uint16_t s) const {
    const ActionMask available = compactAvailable(grid_, s);
    int32_t best = 0;
    bool any = false;
    for (int a = 0; a < kActionCount; ++a) {
        if (!hasAction(available, a)) continue;
        const int32_t q = q_[s * kActionCount + a];
        if (!any || q > best) best = q;
        any = true;
    }
    return best;
}

void CompactQLearning::learn(uint16_t s, int action, int16_t reward, uint16_t next, uint16_t alphaQ15,
                             uint16_t gammaQ15) {
    int16_t& q = q_[s * kActionCount + action];
    const int32_t target = int32_t(reward) * (1 << kQFractionBits) + gammaTimes(stateValue(next), gammaQ15);
    const int32_t updated = int32_t(q) + gammaTimes(target - q, alphaQ15);
    q = static_cast<int16_t>(updated > kInt16Max ? kInt16Max : updated < kInt16Min ? kInt16Min : updated);
}

}  // namespace core
}  // namespace crawlerlab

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

int32_t mulQ15(int32_t v, uint16_t q) {
    // v = hi * 2^16 + lo with hi signed and lo unsigned, so v * q / 2^15 = 2 hi q + lo q / 2^15 and only
    // the second term needs flooring. Both are 16 x 16 -> 32 bit products (__mulhisi3 on the AVR).
    const int16_t hi = static_cast<int16_t>(v >> 16);
    const uint16_t lo = static_cast<uint16_t>(v);
    const int32_t high = static_cast<int32_t>(hi) * static_cast<int32_t>(q);
    const uint32_t low = static_cast<uint32_t>(lo) * static_cast<uint32_t>(q);
    return high * 2 + static_cast<int32_t>(low >> 15);
}

int32_t addSaturated(int32_t a, int32_t b) {
    const int32_t sum = static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
    // Overflow happened iff both operands have the same sign and the sum the other one.
    if (((a ^ sum) & (b ^ sum)) < 0) return a < 0 ? kInt32Min : kInt32Max;
    return sum;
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

void CompactValueIteration::reset() {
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
                            mulQ15(values_[next], gammaQ15));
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
    // Row and column are carried along instead of divided out of s: the inner loop is then four neighbour
    // tests, one multiply each, and no division (a 16-bit division costs ~200 cycles on the AVR).
    int32_t residual = 0;
    uint16_t s = 0;
    const uint8_t cols = grid_.cols;
    for (uint8_t row = 0; row < grid_.rows; ++row) {
        for (uint8_t col = 0; col < cols; ++col, ++s) {
            const int16_t* r = rewards_ + s * kActionCount;
            int32_t best = kInt32Min;
            if (row > 0) best = addSaturated(int32_t(r[Up]) * kFixedOne, mulQ15(values_[s - cols], gammaQ15));
            if (row + 1 < grid_.rows) {
                const int32_t q = addSaturated(int32_t(r[Down]) * kFixedOne, mulQ15(values_[s + cols], gammaQ15));
                if (q > best) best = q;
            }
            if (col > 0) {
                const int32_t q = addSaturated(int32_t(r[Left]) * kFixedOne, mulQ15(values_[s - 1], gammaQ15));
                if (q > best) best = q;
            }
            if (col + 1 < cols) {
                const int32_t q = addSaturated(int32_t(r[Right]) * kFixedOne, mulQ15(values_[s + 1], gammaQ15));
                if (q > best) best = q;
            }
            if (best == kInt32Min) continue;  // a 1x1 grid: no action at all
            const int32_t change = best > values_[s] ? best - values_[s] : values_[s] - best;
            if (change > residual) residual = change;
            values_[s] = best;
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
    const int32_t target = int32_t(reward) * (1 << kQFractionBits) + mulQ15(stateValue(next), gammaQ15);
    const int32_t updated = int32_t(q) + mulQ15(target - q, alphaQ15);
    q = static_cast<int16_t>(updated > kInt16Max ? kInt16Max : updated < kInt16Min ? kInt16Min : updated);
}

}  // namespace core
}  // namespace crawlerlab

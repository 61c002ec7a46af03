// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/compact_exploration.h"

namespace crawlerlab {
namespace core {

namespace {

// round(32768 / sqrt(1 + n)): 1 / sqrt(1 + n) in Q1.15, n = 0 being exactly 1.0.
const uint16_t kInverseRoots[kCompactMaxVisits + 1] = {32768, 23170, 18919, 16384, 14654, 13377, 12385, 11585,
                                                       10923, 10362, 9880,  9459,  9088,  8758,  8461,  8192};

// rho = 0.1 in Q1.15 (0.100006).
const uint16_t kOptimismQ15 = 3277;

// The largest unit for which u * 2^17 (the bonus's c = 2 in Q16.16) still fits an int32.
const int32_t kMaxUnit = 16382;

// d / k rounded to nearest, half away from zero; k > 0.
int32_t divideRounded(int32_t d, int32_t k) {
    return d >= 0 ? (d + k / 2) / k : -((-d + k / 2) / k);
}

// The mean's remainder, a signed nibble -8..7 in the low four bits.
int32_t remainderOf(uint8_t memory) {
    return static_cast<int32_t>((memory & 0x0F) ^ 0x08) - 8;
}

}  // namespace

uint16_t compactBonusFactor(uint8_t visits) {
    return kInverseRoots[visits > kCompactMaxVisits ? kCompactMaxVisits : visits];
}

void CompactExplorer::reset() {
    const uint16_t n = static_cast<uint16_t>(grid_.states() * kActionCount);
    for (uint16_t i = 0; i < n; ++i) memory_[i] = 0;
    range_.reset();
    last_ = -1;
}

int32_t CompactExplorer::unit() const {
    if (range_.empty()) return kCompactPlaceholderUnit;
    const int32_t u = range_.unit();
    return u > kMaxUnit ? kMaxUnit : u;
}

int16_t CompactExplorer::optimism() const {
    return static_cast<int16_t>((unit() * kOptimismQ15 + 16384) >> 15);
}

int CompactExplorer::choose(CompactRule rule, const int32_t q[kActionCount], ActionMask available, uint16_t s,
                            uint16_t epsilonQ15, Rng& rng) const {
    if (rule != CompactRule::Counter) return compactEpsilonGreedy(q, available, epsilonQ15, rng);
    if (available == 0) return -1;
    // argmax q(a) + c u / sqrt(1 + n(s,a)), c = 2: u * 2^17 is 2 u in Q16.16, times 1 / sqrt(1 + n) in Q1.15.
    const int32_t scaledUnit = unit() << 17;
    ActionMask best = 0;
    int32_t bestScore = 0;
    for (int a = 0; a < kActionCount; ++a) {
        if (!hasAction(available, a)) continue;
        const int32_t score = addSaturated(q[a], mulQ15(scaledUnit, compactBonusFactor(visits(s, a))));
        if (best == 0 || score > bestScore) {
            best = actionBit(a);
            bestScore = score;
        } else if (score == bestScore) {
            best |= actionBit(a);
        }
    }
    // TieBreak::RepeatLast: a stroke goes on while it is among the best; other ties are drawn at random.
    if (actionCount(best) == 1) return firstAction(best);
    if (last_ >= 0 && hasAction(best, last_)) return last_;
    return rng.pickAction(best);
}

CompactExplorer::Observation CompactExplorer::observe(uint16_t s, int action, int16_t count, int16_t current) {
    Observation o;
    const int32_t unitBefore = unit();
    o.wasEmpty = range_.empty();
    range_.observe(count);
    o.unitChanged = unit() != unitBefore;
    o.wasEmpty = o.wasEmpty && o.unitChanged;
    uint8_t& memory = memory_[s * kActionCount + action];
    const uint8_t visits = static_cast<uint8_t>(memory >> 4);
    // The mean in 1/16 count: r(s,a) is its whole part rounded, the nibble the rest. The first visit is the
    // count itself; later ones move the mean by (count - mean) / visits, at most by a fifteenth.
    int32_t mean = static_cast<int32_t>(count) * 16;
    if (visits > 0) {
        const int32_t before = static_cast<int32_t>(current) * 16 + remainderOf(memory);
        const int32_t k = visits < kCompactMaxVisits ? visits + 1 : kCompactMaxVisits;
        mean = before + divideRounded(mean - before, k);
    }
    int32_t whole = (mean + 8) >> 4;  // arithmetic shift: floor, so this rounds half up
    int32_t rest = mean - whole * 16;
    if (whole > kInt16Max || whole < kInt16Min) {
        whole = whole > 0 ? kInt16Max : kInt16Min;
        rest = 0;
    }
    const uint8_t counted = visits < kCompactMaxVisits ? static_cast<uint8_t>(visits + 1) : kCompactMaxVisits;
    memory = static_cast<uint8_t>((counted << 4) | (static_cast<uint8_t>(rest) & 0x0F));
    last_ = static_cast<int8_t>(action);
    o.reward = static_cast<int16_t>(whole);
    return o;
}

void CompactExplorer::markAllVisited(const int16_t* rewards) {
    const uint16_t n = static_cast<uint16_t>(grid_.states() * kActionCount);
    for (uint16_t i = 0; i < n; ++i) {
        memory_[i] = 1 << 4;
        if (rewards) range_.observe(rewards[i]);
    }
}

}  // namespace core
}  // namespace crawlerlab

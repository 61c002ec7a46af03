// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/exploration.h"

#include <math.h>

#include "core/best_actions.h"

namespace crawlerlab {
namespace core {

Value EpsilonSchedule::at(int32_t t) const {
    switch (kind) {
    case DecayKind::Exponential: return maxValue(end, start * powf(rate, static_cast<Value>(t)));
    case DecayKind::Linear:
        if (steps <= 0 || t >= steps) return end;
        return start + (end - start) * (static_cast<Value>(t) / static_cast<Value>(steps));
    default: return start;
    }
}

ExplorationOptions rangeCounterExploration() {
    ExplorationOptions o;
    o.rule = ExplorationRule::RangeCounter;
    o.tieBreak = TieBreak::RepeatLast;
    return o;
}

int greedyAction(const Value q[kActionCount], ActionMask available, Rng& rng, TieBreak tie, int last) {
    const ActionMask ties = bestActions(q, available);
    // A single best action needs no random number; random ties draw one.
    if (tie == TieBreak::FirstInOrder || actionCount(ties) == 1) return firstAction(ties);
    if (tie == TieBreak::RepeatLast && last >= 0 && hasAction(ties, last)) return last;
    return rng.pickAction(ties);
}

int epsilonGreedyAction(const Value q[kActionCount], ActionMask available, Value epsilon, Rng& rng, TieBreak tie,
                        int last) {
    if (available == 0) return -1;
    if (rng.uniform() < epsilon) return rng.pickAction(available);
    return greedyAction(q, available, rng, tie, last);
}

bool softmaxProbabilities(const Value q[kActionCount], ActionMask available, Value temperature, Value p[kActionCount]) {
    for (int a = 0; a < kActionCount; ++a) p[a] = 0;
    if (available == 0) return false;
    if (!(temperature > 0)) {
        // The limit T -> 0: the tied-best actions share everything.
        const ActionMask best = bestActions(q, available);
        const Value share = 1.0f / static_cast<Value>(actionCount(best));
        for (int a = 0; a < kActionCount; ++a)
            if (hasAction(best, a)) p[a] = share;
        return true;
    }
    // Subtracting the largest q keeps every exponent <= 0: exp() cannot
    // overflow, and the largest term is exactly 1, so the sum is >= 1.
    Value largest = 0;
    bestActions(q, available, &largest);
    Value sum = 0;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(available, a)) {
            p[a] = expf((q[a] - largest) / temperature);
            sum += p[a];
        }
    for (int a = 0; a < kActionCount; ++a) p[a] /= sum;
    return true;
}

int softmaxAction(const Value q[kActionCount], ActionMask available, Value temperature, Rng& rng) {
    Value p[kActionCount];
    if (!softmaxProbabilities(q, available, temperature, p)) return -1;
    // One uniform number, then the inverse of the cumulative distribution.
    // Rounding can leave the cumulative sum a hair under 1: the last available
    // action takes that remainder.
    const Value u = rng.uniform();
    Value cumulative = 0;
    int last = -1;
    for (int a = 0; a < kActionCount; ++a) {
        if (!hasAction(available, a)) continue;
        last = a;
        cumulative += p[a];
        if (p[a] > 0 && u < cumulative) return a;
    }
    return last;
}

int counterAction(const Value q[kActionCount], ActionMask available, const uint16_t counts[kActionCount], Value bonus,
                  Rng& rng, TieBreak tie, int last) {
    if (available == 0) return -1;
    Value score[kActionCount];
    for (int a = 0; a < kActionCount; ++a) {
        const Value n = counts ? static_cast<Value>(counts[a]) : 0;
        score[a] = q[a] + bonus / sqrtf(1 + n);
    }
    return greedyAction(score, available, rng, tie, last);
}

Value vdbeEpsilonUpdate(Value epsilon, Value valueDifference, Value sigma, int actionsInState) {
    if (actionsInState <= 0) return epsilon;
    // f is tanh(|d| / (2 sigma)): 0 for no change, towards 1 for large ones.
    const Value e = sigma > 0 ? expf(-absValue(valueDifference) / sigma) : (valueDifference == 0 ? 1.0f : 0.0f);
    const Value f = (1 - e) / (1 + e);
    const Value delta = 1.0f / static_cast<Value>(actionsInState);
    return delta * f + (1 - delta) * epsilon;
}

void Explorer::attach(StateId states, const ExplorationStorage& storage, const ExplorationOptions& options) {
    states_ = states;
    storage_ = storage;
    reset(options);
}

void Explorer::reset(const ExplorationOptions& options) {
    range_.reset();
    lastAction_ = -1;
    for (StateId s = 0; s < states_; ++s) {
        if (storage_.stateEpsilon) storage_.stateEpsilon[s] = options.vdbeInitialEpsilon;
        if (storage_.counts)
            for (int a = 0; a < kActionCount; ++a) storage_.counts[s * kActionCount + a] = 0;
    }
}

uint16_t Explorer::count(StateId s, int action) const {
    if (!storage_.counts || s < 0 || s >= states_ || action < 0 || action >= kActionCount) return 0;
    return storage_.counts[s * kActionCount + action];
}

Value Explorer::stateEpsilon(StateId s, Value fallback) const {
    if (!storage_.stateEpsilon || s < 0 || s >= states_) return fallback;
    return storage_.stateEpsilon[s];
}

int Explorer::choose(const ExplorationOptions& options, StateId s, const Value q[kActionCount], ActionMask available,
                     int32_t step, Value epsilon, Rng& rng) const {
    const bool haveCounts = storage_.counts && s >= 0 && s < states_;
    const uint16_t* counts = haveCounts ? storage_.counts + s * kActionCount : nullptr;
    switch (options.rule) {
    case ExplorationRule::Softmax: return softmaxAction(q, available, options.temperature.at(step), rng);
    case ExplorationRule::Counter:
        return counterAction(q, available, counts, options.counterBonus, rng, options.tieBreak, lastAction_);
    case ExplorationRule::RangeCounter:
        return counterAction(q, available, counts, options.rangeBonus * range_.unit(), rng, options.tieBreak,
                             lastAction_);
    case ExplorationRule::Vdbe:
        return epsilonGreedyAction(q, available, stateEpsilon(s, epsilon), rng, options.tieBreak, lastAction_);
    default: return epsilonGreedyAction(q, available, epsilon, rng, options.tieBreak, lastAction_);
    }
}

void Explorer::observe(const ExplorationOptions& options, StateId s, int action, ActionMask available,
                       Value valueDifference) {
    if (s < 0 || s >= states_ || action < 0 || action >= kActionCount) return;
    lastAction_ = action;
    if (storage_.counts) {
        uint16_t& n = storage_.counts[s * kActionCount + action];
        if (n < 0xFFFFu) ++n;
    }
    if (options.rule == ExplorationRule::Vdbe && storage_.stateEpsilon)
        storage_.stateEpsilon[s] =
            vdbeEpsilonUpdate(storage_.stateEpsilon[s], valueDifference, options.vdbeSigma, actionCount(available));
}

bool Explorer::observeReward(Value reward, Value& unitBefore) {
    unitBefore = range_.unit();
    return range_.observe(reward) && range_.unit() != unitBefore;
}

}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/q_learning.h"

namespace crawlerlab {
namespace core {

QLearning::QLearning(StateId states, Value* q, ActionMask* visited)
    : states_(states),
      q_(q),
      visited_(visited),
      steps_(0),
      pendingState_(kNoState),
      pendingAction_(-1),
      actedState_(kNoState),
      actedAvailable_(0) {
    reset();
}

void QLearning::reset() {
    explorer_.reset(options_.exploration);
    for (StateId s = 0; s < states_; ++s) visited_[s] = 0;
    writeUnvisitedValues();
    steps_ = 0;
    pendingState_ = kNoState;
}

void QLearning::setOptions(const QLearningOptions& options) {
    const Value before = unvisitedValue();
    options_ = options;
    if (unvisitedValue() != before) writeUnvisitedValues();
}

Value QLearning::unvisitedValue() const {
    if (options_.exploration.rule != ExplorationRule::RangeCounter) return options_.initialValue;
    const Value horizon = options_.gamma < 1 ? 1 / (1 - options_.gamma) : 1;
    return options_.exploration.rangeOptimism * explorer_.rewardRange().unit() * horizon;
}

void QLearning::writeUnvisitedValues() {
    const Value q0 = unvisitedValue();
    for (StateId s = 0; s < states_; ++s)
        for (int a = 0; a < kActionCount; ++a)
            if (!hasAction(visited_[s], a)) q_[s * kActionCount + a] = q0;
}

int QLearning::act(StateId s, ActionMask available, Rng& rng) {
    actedState_ = s;
    actedAvailable_ = available;
    if (s == pendingState_ && hasAction(available, pendingAction_)) {
        pendingState_ = kNoState;
        return pendingAction_;
    }
    return explorer_.choose(options_.exploration, s, q_ + s * kActionCount, available, steps_, epsilonNow(), rng);
}

Value QLearning::stateValue(StateId s, ActionMask available) const {
    Value best = 0;
    bool any = false;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(available, a) && (!any || q_[s * kActionCount + a] > best)) {
            best = q_[s * kActionCount + a];
            any = true;
        }
    return best;
}

Value QLearning::learn(StateId s, int action, Value reward, StateId next, ActionMask nextAvailable, bool terminal,
                       Rng& rng) {
    ++steps_;
    visited_[s] |= actionBit(action);
    Value unitBefore;
    const bool wasEmpty = explorer_.rewardRange().empty();
    if (explorer_.observeReward(reward, unitBefore) && options_.exploration.rule == ExplorationRule::RangeCounter) {
        if (wasEmpty) {
            // Q holds only optimism in the placeholder unit and backups of zero rewards: it scales exactly.
            const Value scale = explorer_.rewardRange().unit() / unitBefore;
            for (StateId i = 0; i < states_ * kActionCount; ++i) q_[i] *= scale;
        }
        writeUnvisitedValues();
    }
    Value future = 0;
    if (!terminal && nextAvailable != 0) {
        if (options_.sarsa) {
            pendingAction_ = explorer_.choose(options_.exploration, next, q_ + next * kActionCount, nextAvailable,
                                              steps_, epsilonNow(), rng);
            pendingState_ = next;
            future = q_[next * kActionCount + pendingAction_];
        } else {
            future = stateValue(next, nextAvailable);
        }
    }
    Value& q = q_[s * kActionCount + action];
    const Value error = reward + options_.gamma * future - q;
    q += options_.alpha * error;
    // VDBE's delta = 1/|A(s)|. learn() is not told A(s): it is the mask of
    // the act() that chose this action, or else the actions tried in s so far.
    const ActionMask actions = s == actedState_ ? actedAvailable_ : visited_[s];
    explorer_.observe(options_.exploration, s, action, actions, options_.alpha * error);
    return error;
}

ActionMask QLearning::greedy(StateId s, ActionMask available) const {
    return bestActions(q_ + s * kActionCount, available);
}

}  // namespace core
}  // namespace crawlerlab

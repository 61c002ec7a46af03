// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/online_value_iteration.h"

namespace crawlerlab {
namespace core {

OnlineValueIteration::OnlineValueIteration(StateId states, const StateId* next, Value* rewards, Value* values,
                                           ActionMask* visited, Value* scratch)
    : states_(states),
      next_(next),
      rewards_(rewards),
      values_(values),
      visited_(visited),
      scratch_(scratch),
      steps_(0) {
    reset();
}

void OnlineValueIteration::reset() {
    for (StateId s = 0; s < states_; ++s) {
        values_[s] = 0;
        visited_[s] = 0;
        for (int a = 0; a < kActionCount; ++a) {
            const StateId i = s * kActionCount + a;
            rewards_[i] = next_[i] != kNoState ? options_.initialReward : 0;
        }
    }
    steps_ = 0;
    explorer_.reset(options_.exploration);
}

void OnlineValueIteration::setOptions(const OnlineValueIterationOptions& options) {
    const bool newInitialReward = options.initialReward != options_.initialReward;
    const bool newInitialEpsilon = options.exploration.vdbeInitialEpsilon != options_.exploration.vdbeInitialEpsilon;
    options_ = options;
    Value* stateEpsilon = explorer_.storage().stateEpsilon;
    for (StateId s = 0; s < states_; ++s) {
        if (newInitialEpsilon && stateEpsilon && visited_[s] == 0)
            stateEpsilon[s] = options_.exploration.vdbeInitialEpsilon;
        if (!newInitialReward) continue;
        for (int a = 0; a < kActionCount; ++a) {
            const StateId i = s * kActionCount + a;
            if (next_[i] != kNoState && !hasAction(visited_[s], a)) rewards_[i] = options_.initialReward;
        }
    }
}

void OnlineValueIteration::setExplorationStorage(const ExplorationStorage& storage) {
    explorer_.attach(states_, storage, options_.exploration);
}

DeterministicModel OnlineValueIteration::model() const {
    DeterministicModel m = {states_, next_, rewards_};
    return m;
}

int OnlineValueIteration::act(StateId s, Rng& rng) {
    Value q[kActionCount];
    const ActionMask available = modelActionValues(model(), values_, options_.gamma, s, q);
    return explorer_.choose(options_.exploration, s, q, available, steps_, epsilonNow(), rng);
}

Value OnlineValueIteration::learn(StateId s, int action, Value reward) {
    const Value before = values_[s];
    rewards_[s * kActionCount + action] = reward;
    visited_[s] |= actionBit(action);
    ++steps_;
    Value residual;
    if (options_.inPlace || scratch_ == nullptr) {
        residual = sweepModel(model(), options_.gamma, values_, values_);
    } else {
        residual = sweepModel(model(), options_.gamma, values_, scratch_);
        for (StateId i = 0; i < states_; ++i) values_[i] = scratch_[i];
    }
    explorer_.observe(options_.exploration, s, action, modelActions(model(), s), values_[s] - before);
    return residual;
}

ActionMask OnlineValueIteration::greedy(StateId s) const {
    return modelGreedyActions(model(), values_, options_.gamma, s);
}

}  // namespace core
}  // namespace crawlerlab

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
        for (int a = 0; a < kActionCount; ++a) rewards_[s * kActionCount + a] = 0;
    }
    steps_ = 0;
}

DeterministicModel OnlineValueIteration::model() const {
    DeterministicModel m = {states_, next_, rewards_};
    return m;
}

int OnlineValueIteration::act(StateId s, Rng& rng) {
    Value q[kActionCount];
    const ActionMask available = modelActionValues(model(), values_, options_.gamma, s, q);
    return epsilonGreedyAction(q, available, epsilonNow(), rng);
}

Value OnlineValueIteration::learn(StateId s, int action, Value reward) {
    rewards_[s * kActionCount + action] = reward;
    visited_[s] |= actionBit(action);
    ++steps_;
    if (options_.inPlace || scratch_ == nullptr) return sweepModel(model(), options_.gamma, values_, values_);
    const Value residual = sweepModel(model(), options_.gamma, values_, scratch_);
    for (StateId i = 0; i < states_; ++i) values_[i] = scratch_[i];
    return residual;
}

ActionMask OnlineValueIteration::greedy(StateId s) const {
    return modelGreedyActions(model(), values_, options_.gamma, s);
}

}  // namespace core
}  // namespace crawlerlab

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
    explorer_.reset(options_.exploration);
    for (StateId s = 0; s < states_; ++s) {
        values_[s] = 0;
        visited_[s] = 0;
        for (int a = 0; a < kActionCount; ++a) rewards_[s * kActionCount + a] = 0;
    }
    writeUnvisitedRewards();
    steps_ = 0;
}

Value OnlineValueIteration::unvisitedReward() const {
    if (options_.exploration.rule == ExplorationRule::RangeCounter)
        return options_.exploration.rangeOptimism * explorer_.rewardRange().unit();
    return options_.initialReward;
}

void OnlineValueIteration::writeUnvisitedRewards() {
    const Value r0 = unvisitedReward();
    for (StateId s = 0; s < states_; ++s)
        for (int a = 0; a < kActionCount; ++a) {
            const StateId i = s * kActionCount + a;
            if (next_[i] != kNoState && !hasAction(visited_[s], a)) rewards_[i] = r0;
        }
}

void OnlineValueIteration::setOptions(const OnlineValueIterationOptions& options) {
    const Value r0Before = unvisitedReward();
    const bool newInitialEpsilon = options.exploration.vdbeInitialEpsilon != options_.exploration.vdbeInitialEpsilon;
    options_ = options;
    Value* stateEpsilon = explorer_.storage().stateEpsilon;
    if (newInitialEpsilon && stateEpsilon)
        for (StateId s = 0; s < states_; ++s)
            if (visited_[s] == 0) stateEpsilon[s] = options_.exploration.vdbeInitialEpsilon;
    if (unvisitedReward() != r0Before) writeUnvisitedRewards();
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
    Value unitBefore;
    const bool wasEmpty = explorer_.rewardRange().empty();
    if (explorer_.observeReward(reward, unitBefore) && options_.exploration.rule == ExplorationRule::RangeCounter) {
        if (wasEmpty) {
            // V holds only optimism in the placeholder unit (every reward so far was 0): rescale it exactly.
            const Value scale = explorer_.rewardRange().unit() / unitBefore;
            for (StateId i = 0; i < states_; ++i) values_[i] *= scale;
        }
        writeUnvisitedRewards();
    }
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

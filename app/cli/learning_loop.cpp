// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "learning_loop.h"

#include "core/sampling.h"

namespace crawlerlab::cli {

using namespace core;

LearningLoop::LearningLoop(const World& world, const LearnSettings& settings)
    : world_(world),
      view_(world.view()),
      settings_(settings),
      agentRng_(settings.seed),
      // The world's randomness (slip) has its own stream, so the agent's draws do not depend on it.
      worldRng_(settings.seed ^ 0x5bd1e995u),
      next_(world.stateCount() * kActionCount),
      table_(next_.size()),
      values_(world.stateCount()),
      visited_(world.stateCount()),
      state_(world.start) {
    if (settings.algorithm == Algorithm::ValueIteration) {
        // Algorithm 1 knows the moves delta(s,a) but not the rewards: the model's reward table is discarded.
        std::vector<Value> knownRewards(next_.size());
        buildDeterministicModel(view_, next_.data(), knownRewards.data());
        online_ = std::make_unique<OnlineValueIteration>(world.stateCount(), next_.data(), table_.data(),
                                                         values_.data(), visited_.data());
        OnlineValueIterationOptions o;
        o.gamma = settings.gamma;
        o.epsilon.start = settings.epsilon;
        online_->setOptions(o);
    } else {
        qlearning_ = std::make_unique<QLearning>(world.stateCount(), table_.data(), visited_.data());
        QLearningOptions o;
        o.alpha = settings.alpha;
        o.gamma = settings.gamma;
        o.epsilon.start = settings.epsilon;
        o.sarsa = settings.algorithm == Algorithm::Sarsa;
        qlearning_->setOptions(o);
        qlearning_->reset();
    }
}

StepRecord LearningLoop::step() {
    StepRecord r{steps_ + 1, state_, -1, 0, state_, false};
    const ActionMask available = availableActions(view_, state_);
    r.action = online_ ? online_->act(state_, agentRng_) : qlearning_->act(state_, available, agentRng_);
    if (r.action >= 0) {
        const Outcome o = sampleTransition(view_, state_, r.action, worldRng_);
        r.reward = o.reward;
        r.next = o.next;
        const bool terminal = isTerminal(view_, o.next);
        if (online_)
            online_->learn(state_, r.action, o.reward);
        else
            qlearning_->learn(state_, r.action, o.reward, o.next, availableActions(view_, o.next), terminal,
                              agentRng_);
    }
    ++steps_;
    ++episodeSteps_;
    // An episode ends in a terminal, in a dead end, or at the step limit; the next starts at the start cell.
    const bool ended = r.action < 0 || isTerminal(view_, r.next) || availableActions(view_, r.next) == 0 ||
                       episodeSteps_ >= settings_.episodeLimit;
    if (ended) {
        r.episodeEnded = true;
        ++episodes_;
        episodeSteps_ = 0;
        if (qlearning_) qlearning_->endEpisode();
        state_ = world_.start;
    } else {
        state_ = r.next;
    }
    return r;
}

std::vector<Value> LearningLoop::values() const {
    if (online_) return values_;
    std::vector<Value> v(world_.stateCount());
    for (StateId s = 0; s < world_.stateCount(); ++s) v[s] = qlearning_->stateValue(s, availableActions(view_, s));
    return v;
}

std::vector<ActionMask> LearningLoop::policy() const {
    std::vector<ActionMask> p(world_.stateCount());
    for (StateId s = 0; s < world_.stateCount(); ++s)
        p[s] = online_ ? online_->greedy(s) : qlearning_->greedy(s, availableActions(view_, s));
    return p;
}

CycleReport LearningLoop::cycle() const {
    const std::vector<ActionMask> p = policy();
    return cycleOf(world_, p.data(), world_.start);
}

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Fitted value iteration with a neural V-function: the network (mlp.h) over
// the chosen state encoding is trained, full batch over every cell that is not
// a wall, towards the targets V(s) <- max_a r(s,a) + gamma V(delta(s,a)) of
// the current network (0 for terminals and dead ends), `epochs` epochs per
// iteration. delta(s,a) and r(s,a) are core's deterministic model of the world
// (core::buildDeterministicModel); the online mode of the plugin forgets r and
// fills it in as Algorithm 1 learns it. The targets are core::sweepModel's:
// the sweep is the same as the tabular one, with the network's V read.
#include <vector>

#include "core/deterministic_model.h"
#include "mlp.h"
#include "state_encoding.h"
#include "trainers.h"

namespace crawlerlab {

struct NetworkOptions {
    std::vector<int> hidden{16};  ///< units per hidden layer, input side first
    Activation activation = Activation::Tanh;
    EncodingOptions encoding;
};

class FittedValueIteration {
public:
    using Net = Mlp<double>;

    /**
     * Takes the model of `world` (copied), encodes its cells, sizes every buffer and initialises the weights
     * from `seed`. Nothing allocates after this until the next reset().
     */
    void reset(const core::GridWorld& world, const NetworkOptions& network, const TrainerOptions& trainer,
               uint32_t seed);

    /** New trainer constants (or another trainer) from the next epoch, keeping the network. */
    void setTrainerOptions(const TrainerOptions& options) { trainer_.setOptions(options); }

    /** r(s,a) = 0 everywhere: the online mode learns the rewards. */
    void forgetRewards();
    void setReward(core::StateId s, int action, core::Value reward) {
        rewards_[s * core::kActionCount + action] = reward;
    }

    /**
     * One iteration of fitted value iteration: the targets from the current V, then `epochs` epochs of
     * training on them. Returns the training error (MSE) of the last epoch, NaN once diverged.
     */
    double iterate(core::Value gamma, int epochs);

    /** Targets max_a r(s,a) + gamma V(delta(s,a)) of the current V (0 for terminals and dead ends). */
    void computeTargets(core::Value gamma);
    /** Fixed targets instead, one per state (walls ignored): a plain regression problem. */
    void setTargets(const core::Value* perState);

    /**
     * One full-batch epoch on the current targets: forward, error, backpropagation of the gradient, one
     * step of the trainer. Returns the error before the step; NaN (and diverged()) when the error or a
     * weight is no longer finite, after which nothing trains any more until reset().
     */
    double trainEpoch();

    /** Recomputes values() from the current weights (iterate() does it after training). */
    void updateValues();

    /** V(s) of the network for every state (0 for walls), as of the last updateValues(). */
    const std::vector<core::Value>& values() const { return values_; }
    core::DeterministicModel model() const { return {states_, next_.data(), rewards_.data()}; }
    const std::vector<core::Value>& rewards() const { return rewards_; }
    /** The greedy actions of `s` w.r.t. r(s,a) + gamma V(delta(s,a)), ties kept (core::valuesTie). */
    core::ActionMask greedy(core::StateId s, core::Value gamma) const {
        return core::modelGreedyActions(model(), values_.data(), gamma, s);
    }
    core::ActionMask actions(core::StateId s) const { return core::modelActions(model(), s); }

    bool diverged() const { return diverged_; }
    double lastError() const { return lastError_; }
    long long epochs() const { return epochs_; }
    Net& network() { return network_; }
    const Net& network() const { return network_; }
    Trainer<double>& trainer() { return trainer_; }
    /** The training set: the state of every batch column. */
    const std::vector<core::StateId>& trainingStates() const { return trainingStates_; }
    const Net::RowVector& targets() const { return targets_; }

private:
    core::StateId states_ = 0;
    std::vector<core::StateId> next_;
    std::vector<core::Value> rewards_, values_, sweepTargets_;
    std::vector<core::StateId> trainingStates_;
    Net network_;
    Net::RowVector targets_;
    Trainer<double> trainer_;
    bool diverged_ = false;
    double lastError_ = 0;
    long long epochs_ = 0;
};

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "fitted_value_iteration.h"

#include <cmath>
#include <limits>

#include "core/grid_world.h"

namespace crawlerlab {

using namespace core;

void FittedValueIteration::reset(const GridWorld& world, const NetworkOptions& network, const TrainerOptions& trainer,
                                 uint32_t seed) {
    states_ = stateCount(world);
    next_.assign(static_cast<size_t>(states_) * kActionCount, kNoState);
    rewards_.assign(next_.size(), 0);
    buildDeterministicModel(world, next_.data(), rewards_.data());
    values_.assign(states_, 0);
    sweepTargets_.assign(states_, 0);
    // Walls are never reached and have no value: they stay out of the training set.
    trainingStates_.clear();
    for (StateId s = 0; s < states_; ++s)
        if (!isWall(world, s)) trainingStates_.push_back(s);
    const int batch = static_cast<int>(trainingStates_.size());
    network_.configure(encodedSize(network.encoding, world.rows, world.cols), network.hidden, network.activation,
                       batch);
    for (int n = 0; n < batch; ++n) {
        const StateId s = trainingStates_[n];
        encodeState(network.encoding, world.rows, world.cols, rowOf(world, s), colOf(world, s),
                    network_.input().col(n));
    }
    Rng rng(seed);
    network_.initialise(rng);
    trainer_.reset(trainer, network_.parameterCount());
    targets_ = Net::RowVector::Zero(batch);
    diverged_ = false;
    lastError_ = 0;
    epochs_ = 0;
    updateValues();
}

void FittedValueIteration::forgetRewards() {
    for (Value& r : rewards_) r = 0;
}

void FittedValueIteration::computeTargets(Value gamma) {
    sweepModel(model(), gamma, values_.data(), sweepTargets_.data());
    setTargets(sweepTargets_.data());
}

void FittedValueIteration::setTargets(const Value* perState) {
    for (Eigen::Index n = 0; n < targets_.size(); ++n) targets_[n] = perState[trainingStates_[n]];
}

double FittedValueIteration::trainEpoch() {
    if (diverged_) return std::numeric_limits<double>::quiet_NaN();
    network_.forward();
    const double error = network_.loss(targets_);
    ++epochs_;
    if (!std::isfinite(error) || !network_.finite()) {
        diverged_ = true;
        lastError_ = std::numeric_limits<double>::quiet_NaN();
        return lastError_;
    }
    network_.backward(targets_);
    trainer_.step(network_.parameters(), network_.gradient(), error);
    lastError_ = error;
    return error;
}

void FittedValueIteration::updateValues() {
    network_.forward();
    const Net::Matrix& v = network_.output();
    for (Eigen::Index n = 0; n < v.cols(); ++n) values_[trainingStates_[n]] = static_cast<Value>(v(0, n));
    // A finite error can still come with weights that overflowed in the last step.
    if (!network_.finite() || !v.allFinite()) {
        diverged_ = true;
        lastError_ = std::numeric_limits<double>::quiet_NaN();
    }
}

double FittedValueIteration::iterate(Value gamma, int epochs) {
    if (diverged_) return lastError_;
    computeTargets(gamma);
    for (int k = 0; k < epochs && !diverged_; ++k) trainEpoch();
    if (!diverged_) updateValues();
    return lastError_;
}

}  // namespace crawlerlab

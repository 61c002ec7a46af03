// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// RPROP against plain backpropagation on the same data (v* of the flat
// surface) from the same initial weights: fewer epochs to the same error.
#include <gtest/gtest.h>

#include <cstdio>

#include "training_support.h"

using namespace crawlerlab;
using namespace crawlerlab::testing;

namespace {

int epochsFor(TrainerKind kind, const World& world, const std::vector<core::Value>& targets, double goal) {
    NetworkOptions network;
    network.hidden = {16};
    TrainerOptions trainer;
    trainer.kind = kind;
    FittedValueIteration fit;
    fit.reset(world.view(), network, trainer, 1);
    fit.setTargets(targets.data());
    return epochsToError(fit, goal, 20000);
}

TEST(Trainers, RpropReachesTheErrorInFewerEpochsThanBackprop) {
    const World world = presetWorld("preset:flat");
    const std::vector<core::Value> targets = optimalValues(world, 0.95f);
    const double goal = 1e-3;
    const int backprop = epochsFor(TrainerKind::Backprop, world, targets, goal);
    const int minus = epochsFor(TrainerKind::IRpropMinus, world, targets, goal);
    const int plus = epochsFor(TrainerKind::IRpropPlus, world, targets, goal);
    std::printf("epochs to MSE < %g on flat v*: backprop %d, iRprop- %d, iRprop+ %d\n", goal, backprop, minus, plus);
    EXPECT_LE(backprop, 20000) << "backprop never got there";
    EXPECT_LT(minus, backprop);
    EXPECT_LT(plus, backprop);
}

TEST(Trainers, RpropStepSizesStayWithinTheirBounds) {
    TrainerOptions options;
    options.kind = TrainerKind::IRpropMinus;
    options.deltaMax = 0.5;
    options.delta0 = 0.1;
    Trainer<double> trainer;
    trainer.reset(options, 1);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(1), g = Eigen::VectorXd::Ones(1);
    // The same sign again and again: 0.1, 0.12, 0.144, ... capped at 0.5.
    double total = 0;
    for (int k = 0; k < 40; ++k) trainer.step(w, g, 1.0);
    for (int k = 0; k < 40; ++k) total += k == 0 ? 0.1 : std::min(0.1 * std::pow(1.2, k), 0.5);
    EXPECT_NEAR(w[0], -total, 1e-9);
}

TEST(Trainers, IRpropPlusTakesTheStepBackOnlyWhenTheErrorGrew) {
    TrainerOptions options;
    options.kind = TrainerKind::IRpropPlus;
    Trainer<double> grew, fell;
    grew.reset(options, 1);
    fell.reset(options, 1);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(1), b = a;
    const Eigen::VectorXd up = Eigen::VectorXd::Ones(1), down = -up;
    grew.step(a, up, 1.0);  // w = -0.1
    fell.step(b, up, 1.0);
    grew.step(a, down, 2.0);  // sign flip, error grew: back to 0
    fell.step(b, down, 0.5);  // sign flip, error fell: stays
    EXPECT_NEAR(a[0], 0.0, 1e-12);
    EXPECT_NEAR(b[0], -0.1, 1e-12);
}

TEST(Trainers, BackpropIsGradientDescentWithMomentum) {
    TrainerOptions options;
    options.kind = TrainerKind::Backprop;
    options.learningRate = 0.1;
    options.momentum = 0.5;
    Trainer<double> trainer;
    trainer.reset(options, 1);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(1), g = Eigen::VectorXd::Ones(1);
    trainer.step(w, g, 1.0);  // change -0.1
    trainer.step(w, g, 1.0);  // change -0.1 + 0.5 * -0.1 = -0.15
    EXPECT_NEAR(w[0], -0.25, 1e-12);
}

}  // namespace

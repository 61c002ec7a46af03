// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// No heap allocation in the training loop: built with EIGEN_RUNTIME_NO_MALLOC
// (and without NDEBUG, so that Eigen's check asserts), with every Eigen
// allocation forbidden around the epochs and iterations.
#include <gtest/gtest.h>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test needs EIGEN_RUNTIME_NO_MALLOC"
#endif

#include <string>

#include "training_support.h"

using namespace crawlerlab;
using namespace crawlerlab::testing;

namespace {

struct Forbidden {
    Forbidden() { Eigen::internal::set_is_malloc_allowed(false); }
    ~Forbidden() { Eigen::internal::set_is_malloc_allowed(true); }
};

struct Case {
    TrainerKind trainer;
    Activation activation;
    Encoding encoding;
    std::vector<int> hidden;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    const char* names[] = {"IRpropPlusTanhOneHot16", "IRpropMinusLogisticRbf16x16", "BackpropTanhScaled32x8",
                           "IRpropPlusLogisticOneHotLinear", "IRpropPlusTanhRbf64x64"};
    return names[info.index];
}

class NoMalloc : public ::testing::TestWithParam<Case> {};

TEST_P(NoMalloc, TrainingEpochsAndIterationsAllocateNothing) {
    const World world = presetWorld("preset:sutton-3.5");
    NetworkOptions network;
    network.hidden = GetParam().hidden;
    network.activation = GetParam().activation;
    network.encoding.kind = GetParam().encoding;
    TrainerOptions trainer;
    trainer.kind = GetParam().trainer;
    FittedValueIteration fit;
    fit.reset(world.view(), network, trainer, 3);
    {
        Forbidden forbidden;
        for (int k = 0; k < 20; ++k) fit.iterate(0.9f, 10);
        for (int k = 0; k < 50; ++k) fit.trainEpoch();
        fit.updateValues();
    }
    EXPECT_FALSE(fit.diverged());
    EXPECT_EQ(fit.epochs(), 250);
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, NoMalloc,
    ::testing::Values(Case{TrainerKind::IRpropPlus, Activation::Tanh, Encoding::OneHot, {16}},
                      Case{TrainerKind::IRpropMinus, Activation::Logistic, Encoding::Rbf, {16, 16}},
                      Case{TrainerKind::Backprop, Activation::Tanh, Encoding::Scaled, {32, 8}},
                      Case{TrainerKind::IRpropPlus, Activation::Logistic, Encoding::OneHot, {}},
                      Case{TrainerKind::IRpropPlus, Activation::Tanh, Encoding::Rbf, {64, 64}}),
    caseName);

// The check itself is live: an Eigen allocation while forbidden dies.
TEST(NoMallocDeathTest, AnAllocationWhileForbiddenAborts) {
    EXPECT_DEATH(
        {
            Forbidden forbidden;
            Eigen::VectorXd v(100);
            v.setZero();
        },
        "heap allocation is forbidden");
}

}  // namespace

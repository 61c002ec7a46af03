// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Backpropagation against central finite differences, in double, for every
// hidden activation and every state encoding, with one and with two hidden layers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "core/rng.h"
#include "mlp.h"
#include "state_encoding.h"

using namespace crawlerlab;

namespace {

using Net = Mlp<double>;

// The network of a 3 x 4 grid under `encoding`, with targets in [-2, 2] and its weights from a fixed seed.
struct Problem {
    Problem(Activation activation, Encoding encoding, const std::vector<int>& hidden) {
        const int rows = 3, cols = 4;
        options.kind = encoding;
        options.rbfWidth = 1.3;
        net.configure(encodedSize(options, rows, cols), hidden, activation, rows * cols);
        core::Rng rng(7);
        net.initialise(rng);
        // Biases away from 0, so their gradients are checked through non-trivial activations.
        for (Eigen::Index i = 0; i < net.parameterCount(); ++i)
            net.parameters()[i] += 0.2 * (2.0 * rng.uniform() - 1.0);
        targets = Net::RowVector::Zero(rows * cols);
        for (int s = 0; s < rows * cols; ++s) {
            encodeState(options, rows, cols, s / cols, s % cols, net.input().col(s));
            targets[s] = 4.0 * rng.uniform() - 2.0;
        }
    }

    double loss() {
        net.forward();
        return net.loss(targets);
    }

    EncodingOptions options;
    Net net;
    Net::RowVector targets;
};

using Case = std::tuple<Activation, Encoding, int>;

class GradientCheck : public ::testing::TestWithParam<Case> {};

TEST_P(GradientCheck, BackpropagationMatchesFiniteDifferences) {
    const auto [activation, encoding, depth] = GetParam();
    Problem p(activation, encoding, depth == 1 ? std::vector<int>{5} : std::vector<int>{5, 4});
    p.loss();
    p.net.backward(p.targets);
    const Net::Vector analytic = p.net.gradient();
    Net::Vector numeric(analytic.size());
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < analytic.size(); ++i) {
        double& w = p.net.parameters()[i];
        const double saved = w;
        w = saved + h;
        const double up = p.loss();
        w = saved - h;
        const double down = p.loss();
        w = saved;
        numeric[i] = (up - down) / (2 * h);
    }
    const double relative = (analytic - numeric).norm() / std::max(analytic.norm() + numeric.norm(), 1e-12);
    EXPECT_LT(relative, 1e-4) << "analytic " << analytic.transpose() << "\nnumeric  " << numeric.transpose();
    // And weight by weight, so that one wrong layer cannot hide behind a large correct one.
    for (Eigen::Index i = 0; i < analytic.size(); ++i)
        EXPECT_NEAR(analytic[i], numeric[i], 1e-4 * std::max(1.0, std::abs(numeric[i]))) << "parameter " << i;
    EXPECT_GT(analytic.norm(), 1e-3);  // a zero gradient would pass trivially
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    const auto [activation, encoding, depth] = info.param;
    const char* a = activation == Activation::Tanh ? "Tanh" : "Logistic";
    const char* e = encoding == Encoding::Scaled ? "Scaled" : encoding == Encoding::OneHot ? "OneHot" : "Rbf";
    return std::string(a) + e + (depth == 1 ? "OneHidden" : "TwoHidden");
}

INSTANTIATE_TEST_SUITE_P(EveryActivationAndEncoding, GradientCheck,
                         ::testing::Combine(::testing::Values(Activation::Tanh, Activation::Logistic),
                                            ::testing::Values(Encoding::Scaled, Encoding::OneHot, Encoding::Rbf),
                                            ::testing::Values(1, 2)),
                         caseName);

TEST(GradientCheck, LinearNetworkWithoutHiddenLayers) {
    Problem p(Activation::Tanh, Encoding::Rbf, {});
    p.loss();
    p.net.backward(p.targets);
    const Net::Vector analytic = p.net.gradient();
    for (Eigen::Index i = 0; i < analytic.size(); ++i) {
        double& w = p.net.parameters()[i];
        const double saved = w;
        w = saved + 1e-6;
        const double up = p.loss();
        w = saved - 1e-6;
        const double down = p.loss();
        w = saved;
        EXPECT_NEAR(analytic[i], (up - down) / 2e-6, 1e-6) << "parameter " << i;
    }
}

TEST(StateEncoding, ScaledCornersAreMinusOneAndOne) {
    EncodingOptions options;
    options.kind = Encoding::Scaled;
    Eigen::Vector2d x;
    encodeState(options, 5, 3, 4, 0, x);
    EXPECT_DOUBLE_EQ(x[0], 1.0);
    EXPECT_DOUBLE_EQ(x[1], -1.0);
    encodeState(options, 5, 3, 2, 1, x);
    EXPECT_DOUBLE_EQ(x[0], 0.0);
    EXPECT_DOUBLE_EQ(x[1], 0.0);
}

TEST(StateEncoding, RbfPeaksAtTheCellsOwnCentre) {
    EncodingOptions options;
    options.kind = Encoding::Rbf;
    options.rbfWidth = 1.0;
    Eigen::VectorXd x(12);
    encodeState(options, 3, 4, 1, 2, x);
    EXPECT_DOUBLE_EQ(x[1 * 4 + 2], 1.0);
    EXPECT_NEAR(x[1 * 4 + 3], std::exp(-0.5), 1e-12);
    EXPECT_NEAR(x[0 * 4 + 0], std::exp(-2.5), 1e-12);
}

}  // namespace

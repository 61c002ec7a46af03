// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A small multilayer perceptron for the V-function: hidden layers of tanh or
// logistic units and one linear output, trained full batch on the mean squared
// error E = 1/N sum_n (y_n - t_n)^2. Every weight and bias lives in one flat
// parameter vector, so the trainers (trainers.h) treat the network as a vector
// and the gradient check perturbs it element by element.
//
// All buffers (parameters, gradient, the activations and deltas of every layer
// for a batch of N columns) are allocated by configure(); forward(), backward()
// and loss() allocate nothing, which tests/nnapprox checks with Eigen's
// EIGEN_RUNTIME_NO_MALLOC.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/rng.h"

namespace crawlerlab {

enum class Activation { Tanh, Logistic };

template <typename Scalar>
class Mlp {
public:
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
    using RowVector = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;
    using MatrixMap = Eigen::Map<Matrix>;
    using ConstMatrixMap = Eigen::Map<const Matrix>;

    /** `inputs` -> hidden[0] -> ... -> 1 (linear), batches of `batch` columns. */
    void configure(int inputs, const std::vector<int>& hidden, Activation activation, int batch) {
        activation_ = activation;
        sizes_.clear();
        sizes_.push_back(inputs);
        for (int h : hidden) sizes_.push_back(h);
        sizes_.push_back(1);
        offsets_.clear();
        Eigen::Index count = 0;
        for (int l = 0; l + 1 < static_cast<int>(sizes_.size()); ++l) {
            offsets_.push_back(count);
            count += static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);  // W_l then b_l
        }
        parameters_ = Vector::Zero(count);
        gradient_ = Vector::Zero(count);
        // a_[0] is the input batch; a_[l] the outputs of layer l; delta_[l] = dE/dz_l of layer l.
        a_.assign(sizes_.size(), Matrix());
        delta_.assign(sizes_.size(), Matrix());
        for (size_t l = 0; l < sizes_.size(); ++l) {
            a_[l] = Matrix::Zero(sizes_[l], batch);
            delta_[l] = Matrix::Zero(sizes_[l], batch);
        }
    }

    /**
     * Glorot-uniform weights in ±sqrt(6 / (fan_in + fan_out)) (Glorot & Bengio 2010), four times wider for
     * logistic units; zero biases. The same seed gives the same network.
     */
    void initialise(core::Rng& rng) {
        for (int l = 0; l < layers(); ++l) {
            const Scalar scale = (activation_ == Activation::Logistic && l + 1 < layers() ? 4 : 1) *
                                 std::sqrt(Scalar(6) / Scalar(sizes_[l] + sizes_[l + 1]));
            MatrixMap w = weights(l);
            for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = scale * (2 * Scalar(rng.uniform()) - 1);
            bias(l).setZero();
        }
    }

    int layers() const { return static_cast<int>(sizes_.size()) - 1; }
    int inputs() const { return sizes_.front(); }
    Eigen::Index batch() const { return a_.front().cols(); }
    Eigen::Index parameterCount() const { return parameters_.size(); }

    Vector& parameters() { return parameters_; }
    const Vector& parameters() const { return parameters_; }
    /** dE/dθ of the last backward(). */
    const Vector& gradient() const { return gradient_; }

    /** The input batch, inputs x batch, to be filled before forward(). */
    Matrix& input() { return a_.front(); }
    /** The network's outputs of the last forward(), 1 x batch. */
    const Matrix& output() const { return a_.back(); }

    /** Outputs for every column of input(). */
    void forward() {
        for (int l = 0; l < layers(); ++l) {
            Matrix& z = a_[l + 1];
            z.noalias() = weights(l) * a_[l];
            z.colwise() += bias(l);
            if (l + 1 == layers()) break;  // linear output
            if (activation_ == Activation::Tanh)
                z = z.array().tanh();
            else
                z = (Scalar(1) + (-z.array()).exp()).inverse();
        }
    }

    /** E = 1/N sum (y - t)^2 of the last forward() against `targets` (1 x batch). */
    Scalar loss(const RowVector& targets) const { return (output() - targets).squaredNorm() / Scalar(batch()); }

    /** Backpropagation (Rumelhart, Hinton & Williams 1986) of E after forward(): fills gradient(). */
    void backward(const RowVector& targets) {
        const int top = layers();
        delta_[top] = (output() - targets) * (Scalar(2) / Scalar(batch()));
        for (int l = top - 1; l >= 0; --l) {
            // dE/dW_l = delta_{l+1} a_l^T, dE/db_l = sum over the batch of delta_{l+1}.
            gradientWeights(l).noalias() = delta_[l + 1] * a_[l].transpose();
            gradientBias(l) = delta_[l + 1].rowwise().sum();
            if (l == 0) break;  // no delta for the inputs
            delta_[l].noalias() = weights(l).transpose() * delta_[l + 1];
            // f'(z) from f(z): tanh' = 1 - a^2, logistic' = a (1 - a).
            if (activation_ == Activation::Tanh)
                delta_[l].array() *= Scalar(1) - a_[l].array().square();
            else
                delta_[l].array() *= a_[l].array() * (Scalar(1) - a_[l].array());
        }
    }

    bool finite() const { return parameters_.allFinite(); }

    MatrixMap weights(int l) { return MatrixMap(parameters_.data() + offsets_[l], sizes_[l + 1], sizes_[l]); }
    ConstMatrixMap weights(int l) const {
        return ConstMatrixMap(parameters_.data() + offsets_[l], sizes_[l + 1], sizes_[l]);
    }

private:
    Eigen::Map<Vector> bias(int l) { return Eigen::Map<Vector>(parameters_.data() + biasOffset(l), sizes_[l + 1]); }
    MatrixMap gradientWeights(int l) { return MatrixMap(gradient_.data() + offsets_[l], sizes_[l + 1], sizes_[l]); }
    Eigen::Map<Vector> gradientBias(int l) {
        return Eigen::Map<Vector>(gradient_.data() + biasOffset(l), sizes_[l + 1]);
    }
    Eigen::Index biasOffset(int l) const {
        return offsets_[l] + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l];
    }

    Activation activation_ = Activation::Tanh;
    std::vector<int> sizes_;  ///< units per layer, inputs first, 1 last
    std::vector<Eigen::Index> offsets_;
    Vector parameters_, gradient_;
    std::vector<Matrix> a_, delta_;
};

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The two ways of changing the weights after a full-batch gradient: plain
// gradient descent with momentum (backpropagation, Rumelhart, Hinton &
// Williams 1986) and RPROP (Riedmiller & Braun 1992) in the variants iRprop-
// and iRprop+ of Igel & Hüsken 2000. Both work on the network's flat parameter
// vector (mlp.h) and allocate only in reset().
#include <Eigen/Core>
#include <algorithm>

namespace crawlerlab {

enum class TrainerKind { Backprop, IRpropMinus, IRpropPlus };

struct TrainerOptions {
    TrainerKind kind = TrainerKind::IRpropPlus;
    double learningRate = 0.05;  ///< backprop: eta
    double momentum = 0.9;       ///< backprop: alpha
    // RPROP, with Riedmiller & Braun's recommended constants.
    double etaPlus = 1.2;
    double etaMinus = 0.5;
    double delta0 = 0.1;
    double deltaMax = 50;
    double deltaMin = 1e-6;
};

template <typename Scalar>
class Trainer {
public:
    using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

    /** Forgets the previous steps; `count` weights. */
    void reset(const TrainerOptions& options, Eigen::Index count) {
        options_ = options;
        previousGradient_ = Vector::Zero(count);
        stepSize_ = Vector::Constant(count, Scalar(options.delta0));
        previousChange_ = Vector::Zero(count);
        previousError_ = Scalar(-1);
    }

    /** New constants, keeping the state of the steps (the step sizes, the momentum). */
    void setOptions(const TrainerOptions& options) { options_ = options; }
    const TrainerOptions& options() const { return options_; }

    /** One update of `w` from the gradient `g` of the error `error` at `w`. */
    void step(Vector& w, const Vector& g, Scalar error) {
        if (options_.kind == TrainerKind::Backprop)
            backprop(w, g);
        else
            rprop(w, g, error);
        previousError_ = error;
    }

private:
    // Delta w(t) = -eta dE/dw(t) + alpha Delta w(t-1): gradient descent with momentum
    // (Rumelhart, Hinton & Williams 1986, equation 16).
    void backprop(Vector& w, const Vector& g) {
        previousChange_ = Scalar(options_.momentum) * previousChange_ - Scalar(options_.learningRate) * g;
        w += previousChange_;
    }

    // RPROP (Riedmiller & Braun 1992): every weight has its own step size Delta_ij, adapted by the sign of
    // dE/dw_ij(t-1) * dE/dw_ij(t) alone: times eta+ while the sign stays, times eta- when it flips, within
    // [Delta_min, Delta_max]; the weight moves by -sign(dE/dw_ij) Delta_ij. After a sign change the gradient
    // is taken as 0, so the next step neither grows nor shrinks Delta (the "i" of Igel & Hüsken 2000).
    // iRprop- (Igel & Hüsken 2000, figure 2) skips the step of a weight whose sign flipped; iRprop+
    // (figure 1) also takes that weight's last step back, but only when the error grew, E(t) > E(t-1).
    void rprop(Vector& w, const Vector& g, Scalar error) {
        const Scalar etaPlus = Scalar(options_.etaPlus), etaMinus = Scalar(options_.etaMinus);
        const Scalar deltaMax = Scalar(options_.deltaMax), deltaMin = Scalar(options_.deltaMin);
        const bool plus = options_.kind == TrainerKind::IRpropPlus;
        const bool errorGrew = previousError_ >= 0 && error > previousError_;
        for (Eigen::Index i = 0; i < w.size(); ++i) {
            const Scalar gi = g[i];
            const Scalar product = previousGradient_[i] * gi;
            if (product > 0) {
                stepSize_[i] = std::min(stepSize_[i] * etaPlus, deltaMax);
                previousChange_[i] = -sign(gi) * stepSize_[i];
                w[i] += previousChange_[i];
                previousGradient_[i] = gi;
            } else if (product < 0) {
                stepSize_[i] = std::max(stepSize_[i] * etaMinus, deltaMin);
                if (plus && errorGrew) w[i] -= previousChange_[i];  // weight-backtracking, iRprop+ only
                previousChange_[i] = 0;
                previousGradient_[i] = 0;
            } else {
                previousChange_[i] = -sign(gi) * stepSize_[i];
                w[i] += previousChange_[i];
                previousGradient_[i] = gi;
            }
        }
    }

    static Scalar sign(Scalar x) { return x > 0 ? Scalar(1) : x < 0 ? Scalar(-1) : Scalar(0); }

    TrainerOptions options_;
    Vector previousGradient_, stepSize_, previousChange_;
    Scalar previousError_ = -1;
};

}  // namespace crawlerlab

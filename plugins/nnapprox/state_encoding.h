// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the network sees of a state (row, col) of a rows x cols grid:
//  - scaled: two inputs, row and column mapped linearly onto [-1, 1];
//  - one-hot: rows*cols inputs, 1 for the state's cell and 0 elsewhere (the network can then hold any
//    table, which makes it a check of the training more than of the approximation);
//  - rbf: rows*cols Gaussian radial basis functions centred on the cells,
//    exp(-d^2 / (2 width^2)) with d the distance in cells, so that neighbours share what they learn.
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace crawlerlab {

enum class Encoding { Scaled, OneHot, Rbf };

struct EncodingOptions {
    Encoding kind = Encoding::OneHot;
    double rbfWidth = 1.0;  ///< rbf: the Gaussians' standard deviation, in cells
};

/** The number of inputs the encoding gives a rows x cols grid. */
inline int encodedSize(const EncodingOptions& options, int rows, int cols) {
    return options.kind == Encoding::Scaled ? 2 : rows * cols;
}

/** Writes the encoding of (row, col) into `column` (encodedSize() entries). */
template <typename Column>
void encodeState(const EncodingOptions& options, int rows, int cols, int row, int col, Column&& column) {
    using Scalar = typename std::decay_t<Column>::Scalar;
    // A single row or column has no extent to scale over: it sits at 0.
    const auto scale = [](int i, int n) { return n > 1 ? Scalar(2 * i) / Scalar(n - 1) - Scalar(1) : Scalar(0); };
    switch (options.kind) {
    case Encoding::Scaled:
        column[0] = scale(row, rows);
        column[1] = scale(col, cols);
        return;
    case Encoding::OneHot:
        column.setZero();
        column[row * cols + col] = Scalar(1);
        return;
    case Encoding::Rbf: {
        const Scalar twoVariance = Scalar(2 * options.rbfWidth * options.rbfWidth);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const Scalar d2 = Scalar((r - row) * (r - row) + (c - col) * (c - col));
                column[r * cols + c] = std::exp(-d2 / twoVariance);
            }
        return;
    }
    }
}

}  // namespace crawlerlab

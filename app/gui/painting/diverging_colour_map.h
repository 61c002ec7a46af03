// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The value table's colours: a diverging map (red for negative, white for zero,
// blue for positive) symmetric around zero, so the sign of a value is visible
// from the back of a classroom and equal magnitudes look equally strong.
#include <QColor>

namespace crawlerlab::gui {

class DivergingColourMap {
public:
    /** Values of magnitude `limit` or more get the strongest colour; a limit of 0 maps everything to white. */
    explicit DivergingColourMap(double limit = 1.0);

    double limit() const { return limit_; }
    QColor colourOf(double value) const;

    /** Black or white, whichever reads better on `background`. */
    static QColor textColourOn(const QColor& background);

private:
    double limit_;
};

}  // namespace crawlerlab::gui

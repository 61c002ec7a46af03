// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/painting/diverging_colour_map.h"

#include <cmath>

namespace crawlerlab::gui {

namespace {
// The ends of ColorBrewer's RdBu scheme: dark enough to tell apart on a washed-out projector.
const QColor kNegative(178, 24, 43);
const QColor kZero(247, 247, 247);
const QColor kPositive(33, 102, 172);

QColor mix(const QColor& from, const QColor& to, double t) {
    return QColor::fromRgbF(static_cast<float>(from.redF() + (to.redF() - from.redF()) * t),
                            static_cast<float>(from.greenF() + (to.greenF() - from.greenF()) * t),
                            static_cast<float>(from.blueF() + (to.blueF() - from.blueF()) * t));
}
}  // namespace

DivergingColourMap::DivergingColourMap(double limit) : limit_(std::isfinite(limit) ? std::fabs(limit) : 0.0) {}

QColor DivergingColourMap::colourOf(double value) const {
    if (!std::isfinite(value)) return QColor(255, 0, 255);  // a diverged value must stand out, not hide
    if (limit_ <= 0) return kZero;
    // Linear, with a floor: values of one sign that differ by a third (a crawler's V) still look different,
    // and a small non-zero value is not mistaken for zero.
    const double magnitude = std::fmin(std::fabs(value) / limit_, 1.0);
    const double t = magnitude == 0 ? 0 : 0.12 + 0.88 * magnitude;
    return mix(kZero, value < 0 ? kNegative : kPositive, t);
}

QColor DivergingColourMap::textColourOn(const QColor& background) {
    const double luminance = 0.2126 * background.redF() + 0.7152 * background.greenF() + 0.0722 * background.blueF();
    return luminance < 0.5 ? Qt::white : Qt::black;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Axis ticks a class can read: 1, 2, 2.5 or 5 times a power of ten, labelled with the decimals the step needs
// and k, M, G or T as the value table writes large numbers ("0, 20M, 40M, 60M", "0.35, 0.4", "1e18"), never
// "57134325", "19973193.8" or "1000000000G".
// niceTicks() is the arithmetic (Heckbert's nice numbers); showTicks() puts them on a Qt Charts category axis,
// whose labels sit on the tick values.
#include <QString>
#include <QStringList>
#include <vector>

QT_BEGIN_NAMESPACE
class QCategoryAxis;
QT_END_NAMESPACE

namespace crawlerlab::charts {

struct AxisTicks {
    double low = 0;  ///< the axis' range: the first and the last tick, around the data
    double high = 1;
    double step = 1;  ///< between two ticks
    std::vector<double> values;
    QStringList labels;
};

/**
 * At most `maxTicks` (at least 2) nice ticks that cover [low, high]. An empty or reversed range is widened
 * around its value; non-finite bounds give the range [0, 1]. `wholeNumbers` (an axis of steps, episodes or a
 * counter) keeps the ticks on whole numbers: 0, 1, 2 rather than 0, 0.5, 1.
 */
AxisTicks niceTicks(double low, double high, int maxTicks = 5, bool wholeNumbers = false);

/** `value` as a tick label for ticks `step` apart: "1.5M", "250k", "0.05", "-2", "2.5e18". */
QString tickLabel(double value, double step, double largestMagnitude);

/** Shows `ticks` on `axis`: its range, a tick line and a label at each value. */
void showTicks(QCategoryAxis* axis, const AxisTicks& ticks);

}  // namespace crawlerlab::charts

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The charts of an experiment, built with Qt Charts for both crawlerlab-cli (exported offscreen) and the
// GUI (shown in a QChartView): the learning curve, mean and 95 % band per swept value, and the summary
// bars. The caller owns the returned chart.
#include <QColor>
#include <QString>

#include "app/experiment/experiment_results.h"

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace crawlerlab::charts {

enum class Curve {
    MovingAverage,  ///< the reward's moving average per step (what the robot earned)
    CycleAverage,   ///< the greedy cycle's average reward (how fast the learned gait is)
};

/** The colour of value `index`'s series; fixed, so a test knows what to look for in a PNG. */
QColor seriesColour(int index);

/** "γ = 0.9" for a swept gamma, the label alone for an algorithm id. */
QString valueName(const ExperimentSpec& spec, int index);

/** How many seeds the lines are over: the runs that ended per value ("7", or "3–5" when the values differ). */
QString seedsShown(const ExperimentResults& results);

/** Mean line and translucent 95 % band per value, one colour each, with a legend; at most `maxPoints` per line. */
QChart* learningCurveChart(const ExperimentResults& results, Curve curve, int maxPoints = 500);

/** Per value: the final greedy-cycle average (mean over seeds) beside the optimal gait's average. */
QChart* summaryBarChart(const ExperimentResults& results);

}  // namespace crawlerlab::charts

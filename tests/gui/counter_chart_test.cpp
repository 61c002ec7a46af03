// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The robot panel's chart of the counter c has ticks on nice numbers, as the learning curves have: a class
// reads 0 50 100 150, not -26 10 46 82 118.
#include "app/gui/robot/counter_chart.h"

#include <gtest/gtest.h>

#include <QValueAxis>
#include <cmath>

namespace crawlerlab::gui::testing {
namespace {

/** `value` is a whole multiple of `step`, and `step` is 1, 2, 2.5 or 5 times a power of ten. */
bool onNiceStep(double value, double step) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(step)));
    const double factor = step / magnitude;
    bool niceFactor = false;
    for (double nice : {1.0, 2.0, 2.5, 5.0}) niceFactor = niceFactor || std::fabs(factor - nice) < 1e-9;
    return niceFactor && std::fabs(value / step - std::round(value / step)) < 1e-9;
}

TEST(CounterChart, TheAxisOfTheCounterHasNiceTicksAroundTheData) {
    CounterChart chart;
    // As the robot walked back a little, then forward: c from -20 to 115.
    chart.addPoint(0.0, -20);
    chart.addPoint(1.0, 40);
    chart.addPoint(2.5, 115);
    const QValueAxis* axis = chart.counterAxis();
    ASSERT_GE(axis->tickCount(), 2);
    EXPECT_LE(axis->min(), -20);
    EXPECT_GE(axis->max(), 115);
    const double step = (axis->max() - axis->min()) / (axis->tickCount() - 1);
    for (int i = 0; i < axis->tickCount(); ++i) {
        const double tick = axis->min() + i * step;
        EXPECT_TRUE(onNiceStep(tick, step)) << "tick " << tick << " of step " << step;
    }
    // Not more than a step of room beyond the data at either end.
    EXPECT_GT(axis->min(), -20 - step);
    EXPECT_LT(axis->max(), 115 + step);
}

}  // namespace
}  // namespace crawlerlab::gui::testing

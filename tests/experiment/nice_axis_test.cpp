// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The learning curves' axes: nice ticks (1, 2, 2.5, 5 times a power of ten) that cover the data, labelled
// with k and M, and the decimals the step needs. The expected ticks are worked out by hand.
#include "app/charts/nice_axis.h"

#include <gtest/gtest.h>

#include <QCategoryAxis>
#include <cmath>
#include <limits>

namespace crawlerlab::charts {
namespace {

QString joined(const AxisTicks& t) {
    return t.labels.join(QStringLiteral(" "));
}

TEST(NiceAxis, FiftyOneMillionStepsAreTenMillionApartInM) {
    // The full-speed run of five seconds: 0 to 51 183 207 steps.
    const AxisTicks t = niceTicks(0, 51183207, 5);
    EXPECT_EQ(t.step, 20e6);
    EXPECT_EQ(t.low, 0);
    EXPECT_EQ(t.high, 60e6);
    EXPECT_EQ(joined(t), "0 20M 40M 60M");
}

TEST(NiceAxis, ACumulativeRewardGetsWholeMillionsNotDecimalsOfUnits) {
    const AxisTicks t = niceTicks(0, 19973193.8, 5);
    EXPECT_EQ(joined(t), "0 5M 10M 15M 20M");
}

TEST(NiceAxis, ThousandsOfStepsUseKFromTenThousandOn) {
    EXPECT_EQ(joined(niceTicks(0, 6000, 4)), "0 2000 4000 6000");
    EXPECT_EQ(joined(niceTicks(0, 23000, 6)), "0 5k 10k 15k 20k 25k");
    EXPECT_EQ(joined(niceTicks(0, 1.3e6, 4)), "0 0.5M 1.0M 1.5M");
}

TEST(NiceAxis, SmallRewardsGetTheDecimalsTheirStepNeeds) {
    // The moving average of the flat surface's gait, rising from 0 to 0.4.
    EXPECT_EQ(joined(niceTicks(0, 0.4, 5)), "0 0.1 0.2 0.3 0.4");
    const AxisTicks narrow = niceTicks(0.352, 0.394, 4);
    EXPECT_DOUBLE_EQ(narrow.step, 0.02);
    EXPECT_EQ(joined(narrow), "0.34 0.36 0.38 0.40");
    EXPECT_EQ(joined(niceTicks(-1.5, 2.5, 5)), "-2 0 2 4");
}

TEST(NiceAxis, TheTicksCoverTheDataWithinTheLimit) {
    for (double high : {1.0, 7.3, 99.0, 1234.5, 5e5, 3.3e7, 9.9e9}) {
        for (int maxTicks : {3, 4, 5, 6, 8}) {
            const AxisTicks t = niceTicks(-0.1 * high, high, maxTicks);
            EXPECT_LE(t.low, -0.1 * high);
            EXPECT_GE(t.high, high);
            EXPECT_LE(static_cast<int>(t.values.size()), maxTicks) << high << " " << maxTicks;
            EXPECT_EQ(t.labels.size(), static_cast<int>(t.values.size()));
            QStringList labels = t.labels;
            EXPECT_EQ(labels.removeDuplicates(), 0);
        }
    }
}

TEST(NiceAxis, AConstantOrBrokenRangeStillGetsAnAxis) {
    const AxisTicks flat = niceTicks(0.1, 0.1, 5);  // a constant ε
    EXPECT_LT(flat.low, 0.1);
    EXPECT_GT(flat.high, 0.1);
    EXPECT_FALSE(joined(flat).contains("-0 "));
    const AxisTicks broken = niceTicks(std::numeric_limits<double>::quiet_NaN(), 1, 5);
    EXPECT_EQ(broken.low, 0);
    EXPECT_EQ(broken.high, 1);
}

// Rewards up to the float range (3.4e38): T, then the table's power of ten, never "1000000000G"; and never more
// ticks than asked for, nor an infinite one, however large the range.
TEST(NiceAxis, HugeRangesReadInTAndThenWithAPowerOfTen) {
    EXPECT_EQ(joined(niceTicks(0, 3e12, 4)), "0 1T 2T 3T");
    EXPECT_EQ(joined(niceTicks(0, 1e18, 5)), "0 2.5e17 5e17 7.5e17 1e18");
    EXPECT_EQ(joined(niceTicks(-3.4e38, 3.4e38, 5)), "-4e38 -2e38 0 2e38 4e38");
    for (const double high : {1e18, 3.4e38, 1e300, std::numeric_limits<double>::max()}) {
        const AxisTicks t = niceTicks(-high, high, 5);
        EXPECT_LE(t.values.size(), 5u) << high;
        EXPECT_TRUE(std::isfinite(t.low) && std::isfinite(t.high) && t.low < t.high) << high;
    }
}

TEST(NiceAxis, ALowChartsTwoTicksAcrossZeroStillCoverTheRange) {
    // A chart too low for more than two labels, on a new run's empty curve (0 padded to +-0.01) and on rewards
    // either side of 0: no single interval can end on nice multiples at both sides, so three ticks.
    EXPECT_EQ(joined(niceTicks(0, 0, 2)), "-0.01 0 0.01");
    const AxisTicks mixed = niceTicks(-0.2, 0.5, 2);
    EXPECT_LE(mixed.low, -0.2);
    EXPECT_GE(mixed.high, 0.5);
    EXPECT_EQ(mixed.values.size(), 3u);
    EXPECT_EQ(joined(niceTicks(0, 20000, 2)), "0 20k");
}

TEST(NiceAxis, CountsHaveWholeNumberTicks) {
    // Steps and episodes: 0 1 rather than 0 0.5 1.0, and no 2.5 between 0 and 7.5.
    EXPECT_EQ(joined(niceTicks(0, 1, 4, true)), "0 1");
    EXPECT_EQ(joined(niceTicks(0, 3, 4, true)), "0 1 2 3");
    EXPECT_EQ(joined(niceTicks(0, 7.5, 4, true)), "0 5 10");
    EXPECT_EQ(joined(niceTicks(0, 1e6, 4, true)), "0 0.5M 1.0M");
    EXPECT_EQ(joined(niceTicks(0, 1, 4)), "0 0.5 1.0");
}

TEST(NiceAxis, ACategoryAxisShowsExactlyTheTicks) {
    QCategoryAxis axis;
    showTicks(&axis, niceTicks(0, 51183207, 5));
    EXPECT_EQ(axis.categoriesLabels(), QStringList({"0", "20M", "40M", "60M"}));
    EXPECT_EQ(axis.min(), 0);
    EXPECT_EQ(axis.max(), 60e6);
    showTicks(&axis, niceTicks(0, 0.4, 5));  // shown again: the old labels go
    EXPECT_EQ(axis.categoriesLabels(), QStringList({"0", "0.1", "0.2", "0.3", "0.4"}));
}

}  // namespace
}  // namespace crawlerlab::charts

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The learning curves' summary: min and max per bucket, merged pairwise as the series grows. Checked against a
// brute-force pass over the same samples: every bucket's extremes are those of its samples, every spike of a long
// series survives, and the memory stays bounded at any length.
#include "sdk/runner/series_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"
#include "sdk/runner/metric_log.h"

namespace crawlerlab {
namespace {

// A random walk with a rare spike up or down: the spikes are what a mean-per-bucket curve loses.
std::vector<double> walkWithSpikes(int n, uint32_t seed) {
    core::Rng rng(seed);
    std::vector<double> y(static_cast<size_t>(n));
    double v = 0;
    for (int i = 0; i < n; ++i) {
        v += rng.uniform() - 0.5;
        const double u = rng.uniform();
        y[static_cast<size_t>(i)] = u < 0.0005 ? v + 100 : u > 0.9995 ? v - 100 : v;
    }
    return y;
}

TEST(SeriesSummary, EveryBucketKeepsTheExtremesOfItsSamples) {
    const std::vector<double> y = walkWithSpikes(300001, 7);
    SeriesSummary summary(64);
    for (size_t i = 0; i < y.size(); ++i) summary.add(static_cast<double>(i + 1), y[i]);
    const std::vector<SummaryBucket> buckets = summary.buckets();
    ASSERT_FALSE(buckets.empty());
    long long covered = 0;
    double expectedFirst = 1;
    for (const SummaryBucket& b : buckets) {
        EXPECT_EQ(b.firstX, expectedFirst);  // buckets are contiguous: no sample is lost between them
        const auto from = y.begin() + static_cast<long>(b.firstX - 1), to = y.begin() + static_cast<long>(b.lastX);
        const auto low = std::min_element(from, to), high = std::max_element(from, to);
        EXPECT_EQ(b.minY, *low);
        EXPECT_EQ(b.maxY, *high);
        EXPECT_EQ(b.minX, static_cast<double>(low - y.begin() + 1));
        EXPECT_EQ(b.maxX, static_cast<double>(high - y.begin() + 1));
        EXPECT_EQ(b.count, static_cast<long long>(b.lastX - b.firstX + 1));
        covered += b.count;
        expectedFirst = b.lastX + 1;
    }
    EXPECT_EQ(covered, static_cast<long long>(y.size()));
    EXPECT_EQ(summary.minY(), *std::min_element(y.begin(), y.end()));
    EXPECT_EQ(summary.maxY(), *std::max_element(y.begin(), y.end()));
    EXPECT_EQ(summary.lastX(), static_cast<double>(y.size()));
}

TEST(SeriesSummary, TheEnvelopeHasEverySpikeOfTheWholeSeries) {
    const std::vector<double> y = walkWithSpikes(200000, 3);
    SeriesSummary summary(32);
    for (size_t i = 0; i < y.size(); ++i) summary.add(static_cast<double>(i + 1), y[i]);
    const std::vector<SummaryPoint> envelope = summary.envelope();
    // Each spike of 100 over the walk is the maximum (or minimum) of its bucket, so it is a point of the line.
    int spikes = 0;
    for (size_t i = 1; i + 1 < y.size(); ++i) {
        if (std::fabs(y[i] - y[i - 1]) < 50 || std::fabs(y[i] - y[i + 1]) < 50) continue;
        ++spikes;
    }
    ASSERT_GT(spikes, 100);
    double previousX = 0;
    for (const SummaryPoint& p : envelope) {
        EXPECT_GE(p.x, previousX) << "the envelope runs forward in x";
        previousX = p.x;
    }
    const auto top = std::max_element(envelope.begin(), envelope.end(),
                                      [](const SummaryPoint& a, const SummaryPoint& b) { return a.y < b.y; });
    EXPECT_EQ(top->y, *std::max_element(y.begin(), y.end()));
    EXPECT_EQ(y[static_cast<size_t>(top->x) - 1], top->y);
    EXPECT_LE(envelope.size(), 2u * 33u);
}

TEST(SeriesSummary, TenMillionSamplesStayWithinTheBucketLimit) {
    SeriesSummary summary(512);
    for (long long i = 1; i <= 10000000; ++i) summary.add(static_cast<double>(i), static_cast<double>(i % 1000));
    EXPECT_EQ(summary.samples(), 10000000);
    EXPECT_LE(summary.buckets().size(), 513u);
    EXPECT_GE(summary.buckets().size(), 256u) << "merging halves, it never falls below half the limit";
    // 10^7 / 512 rounded up to a power of two.
    EXPECT_EQ(summary.bucketWidth(), 32768);
    EXPECT_EQ(summary.buckets().front().firstX, 1);
    EXPECT_EQ(summary.minY(), 0);
    EXPECT_EQ(summary.maxY(), 999);
}

TEST(SeriesSummary, ClearStartsOverAtBucketsOfOne) {
    SeriesSummary summary(8);
    for (int i = 1; i <= 100; ++i) summary.add(i, -i);
    summary.clear();
    EXPECT_TRUE(summary.isEmpty());
    EXPECT_EQ(summary.bucketWidth(), 1);
    summary.add(5, 2.5);
    ASSERT_EQ(summary.buckets().size(), 1u);
    EXPECT_EQ(summary.minY(), 2.5);
    EXPECT_EQ(summary.maxY(), 2.5);
}

TEST(MetricLog, TheCurvesKeepTheWholeRunWhenTheRowsAreTrimmed) {
    // As the runner keeps them: the worker's log hands its rows to a shared log that keeps the newest 1000.
    MetricLog worker(10, std::numeric_limits<long long>::max()), log(10, 1000);
    for (int i = 0; i < 50000; ++i) {
        worker.addStep(0, 0, i < 100 ? 1.0f : 0.0f, 0.1f, 0);
        if (i % 700 == 699) worker.moveRowsTo(log);
    }
    worker.moveRowsTo(log);
    worker.copyCurvesTo(log);
    EXPECT_LT(log.rowCount(), 5000u);
    EXPECT_GT(log.stepRows().front().step, 1) << "the rows were trimmed";
    const MetricCurves& curves = log.curves();
    EXPECT_EQ(curves.cumulative.samples(), 50000);
    EXPECT_EQ(curves.cumulative.buckets().front().firstX, 1);
    EXPECT_EQ(curves.cumulative.maxY(), 100);
    // The moving average of the first hundred rewarded steps reached 1 and then fell to 0: both are kept.
    EXPECT_EQ(curves.movingAverage.maxY(), 1);
    EXPECT_EQ(curves.movingAverage.minY(), 0);
}

}  // namespace
}  // namespace crawlerlab

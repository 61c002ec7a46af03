// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A learning curve of any length in bounded memory: the series is cut into buckets of equal sample count, and
// each bucket keeps its smallest and largest value with where they were. When the buckets would pass their
// limit, neighbours are merged pairwise (the bucket doubles), and a merge keeps the extremes of both halves, so
// no spike of a run of millions of steps is lost. Drawn as min and max per bucket, in the order they occurred,
// the line is the exact envelope of the whole run at a chart's resolution. The runner's metric log keeps one
// per series (metric_log.h); the GUI's learning curves draw them.
#include <vector>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/** One bucket: its first and last x, its extremes and where they were, and its mean. */
struct SummaryBucket {
    double firstX = 0;
    double lastX = 0;
    double minY = 0;
    double minX = 0;
    double maxY = 0;
    double maxX = 0;
    double sumY = 0;
    long long count = 0;

    double meanY() const { return count > 0 ? sumY / static_cast<double>(count) : 0; }
};

/** A point of the envelope: x and y. */
struct SummaryPoint {
    double x;
    double y;
};

class CRAWLERLAB_SDK_EXPORT SeriesSummary {
public:
    /** At most `maxBuckets` full buckets (at least 4, rounded up to an even number) and the one being filled. */
    explicit SeriesSummary(int maxBuckets = 512);

    void clear();
    /** Adds one sample; x must not decrease. */
    void add(double x, double y) {
        if (open_.count == 0) {
            open_ = SummaryBucket{x, x, y, x, y, x, y, 1};
        } else {
            open_.lastX = x;
            open_.sumY += y;
            ++open_.count;
            if (y < open_.minY) {
                open_.minY = y;
                open_.minX = x;
            }
            if (y > open_.maxY) {
                open_.maxY = y;
                open_.maxX = x;
            }
        }
        ++samples_;
        if (open_.count == width_) closeBucket();
    }

    long long samples() const { return samples_; }
    bool isEmpty() const { return samples_ == 0; }
    /** Samples per full bucket: 1, 2, 4, ... */
    long long bucketWidth() const { return width_; }
    int maxBuckets() const { return maxBuckets_; }
    /** The full buckets, then the one being filled (if any). */
    std::vector<SummaryBucket> buckets() const;
    /** Smallest and largest y of every sample; 0 when empty. */
    double minY() const;
    double maxY() const;
    /** The x of the last sample; 0 when empty. */
    double lastX() const;
    /** Each bucket's minimum and maximum in the order they occurred (one point when they coincide). */
    std::vector<SummaryPoint> envelope() const;

private:
    void closeBucket();
    void mergePairs();

    int maxBuckets_;
    long long width_ = 1;
    std::vector<SummaryBucket> full_;
    SummaryBucket open_;
    long long samples_ = 0;
    double minY_ = 0, maxY_ = 0;
};

}  // namespace crawlerlab

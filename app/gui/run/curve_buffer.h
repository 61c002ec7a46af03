// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// One learning-curve series, downsampled as it grows: values are averaged in buckets of equal step count, and
// when the series would pass its point limit, neighbouring buckets are merged pairwise (the bucket doubles).
// A run of millions of steps so costs at most `maxPoints` points to draw, and each point is a true average.
#include <QList>
#include <QPointF>

namespace crawlerlab::gui {

class CurveBuffer {
public:
    explicit CurveBuffer(int maxPoints = 2000);

    void clear();
    /** Adds one sample (x increasing). */
    void add(double x, double y);

    /** The points to draw: every full bucket, then the one being filled. */
    QList<QPointF> points() const;
    int bucketSize() const { return bucket_; }
    long long samples() const { return samples_; }
    bool isEmpty() const { return samples_ == 0; }
    /** Smallest and largest y of the points; (0, 0) when empty. */
    double minY() const;
    double maxY() const;

private:
    void halve();

    int maxPoints_;
    int bucket_ = 1;  ///< samples per point
    QList<QPointF> full_;
    double sumX_ = 0, sumY_ = 0;
    int pending_ = 0;
    long long samples_ = 0;
};

}  // namespace crawlerlab::gui

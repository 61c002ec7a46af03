// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/curve_buffer.h"

#include <algorithm>

namespace crawlerlab::gui {

CurveBuffer::CurveBuffer(int maxPoints) : maxPoints_(std::max(4, maxPoints)) {
    full_.reserve(maxPoints_);
}

void CurveBuffer::clear() {
    bucket_ = 1;
    full_.clear();
    sumX_ = sumY_ = 0;
    pending_ = 0;
    samples_ = 0;
}

void CurveBuffer::add(double x, double y) {
    sumX_ += x;
    sumY_ += y;
    ++pending_;
    ++samples_;
    if (pending_ < bucket_) return;
    full_.append(QPointF(sumX_ / pending_, sumY_ / pending_));
    sumX_ = sumY_ = 0;
    pending_ = 0;
    if (full_.size() >= maxPoints_) halve();
}

void CurveBuffer::halve() {
    // Pairs of equal buckets average to the mean of the doubled bucket.
    QList<QPointF> merged;
    merged.reserve(maxPoints_);
    for (qsizetype i = 0; i + 1 < full_.size(); i += 2) merged.append((full_[i] + full_[i + 1]) / 2);
    if (full_.size() % 2 == 1) {
        // The odd bucket out becomes the start of the bigger bucket being filled.
        const QPointF& last = full_.back();
        sumX_ += last.x() * bucket_;
        sumY_ += last.y() * bucket_;
        pending_ += bucket_;
    }
    full_ = std::move(merged);
    bucket_ *= 2;
}

QList<QPointF> CurveBuffer::points() const {
    QList<QPointF> out = full_;
    if (pending_ > 0) out.append(QPointF(sumX_ / pending_, sumY_ / pending_));
    return out;
}

double CurveBuffer::minY() const {
    const QList<QPointF> p = points();
    double low = p.isEmpty() ? 0 : p.front().y();
    for (const QPointF& q : p) low = std::min(low, q.y());
    return low;
}

double CurveBuffer::maxY() const {
    const QList<QPointF> p = points();
    double high = p.isEmpty() ? 0 : p.front().y();
    for (const QPointF& q : p) high = std::max(high, q.y());
    return high;
}

}  // namespace crawlerlab::gui

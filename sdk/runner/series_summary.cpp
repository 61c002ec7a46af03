// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/series_summary.h"

#include <algorithm>

namespace crawlerlab {

namespace {
// The two halves' extremes: the smaller minimum and the larger maximum survive, with where they were.
SummaryBucket merged(const SummaryBucket& a, const SummaryBucket& b) {
    SummaryBucket m;
    m.firstX = a.firstX;
    m.lastX = b.lastX;
    const bool minFromB = b.minY < a.minY;
    m.minY = minFromB ? b.minY : a.minY;
    m.minX = minFromB ? b.minX : a.minX;
    const bool maxFromB = b.maxY > a.maxY;
    m.maxY = maxFromB ? b.maxY : a.maxY;
    m.maxX = maxFromB ? b.maxX : a.maxX;
    m.sumY = a.sumY + b.sumY;
    m.count = a.count + b.count;
    return m;
}
}  // namespace

SeriesSummary::SeriesSummary(int maxBuckets) : maxBuckets_(std::max(4, maxBuckets + (maxBuckets & 1))) {
    full_.reserve(static_cast<size_t>(maxBuckets_));
}

void SeriesSummary::clear() {
    width_ = 1;
    full_.clear();
    open_ = SummaryBucket();
    samples_ = 0;
    minY_ = maxY_ = 0;
}

void SeriesSummary::closeBucket() {
    if (full_.empty()) {
        minY_ = open_.minY;
        maxY_ = open_.maxY;
    } else {
        minY_ = std::min(minY_, open_.minY);
        maxY_ = std::max(maxY_, open_.maxY);
    }
    full_.push_back(open_);
    open_ = SummaryBucket();
    if (static_cast<int>(full_.size()) == maxBuckets_) mergePairs();
}

void SeriesSummary::mergePairs() {
    // maxBuckets_ is even, so every full bucket has a partner and the buckets stay of equal width.
    const size_t half = full_.size() / 2;
    for (size_t i = 0; i < half; ++i) full_[i] = merged(full_[2 * i], full_[2 * i + 1]);
    full_.resize(half);
    width_ *= 2;
}

std::vector<SummaryBucket> SeriesSummary::buckets() const {
    std::vector<SummaryBucket> out = full_;
    if (open_.count > 0) out.push_back(open_);
    return out;
}

double SeriesSummary::minY() const {
    if (samples_ == 0) return 0;
    if (full_.empty()) return open_.minY;
    return open_.count > 0 ? std::min(minY_, open_.minY) : minY_;
}

double SeriesSummary::maxY() const {
    if (samples_ == 0) return 0;
    if (full_.empty()) return open_.maxY;
    return open_.count > 0 ? std::max(maxY_, open_.maxY) : maxY_;
}

double SeriesSummary::lastX() const {
    if (open_.count > 0) return open_.lastX;
    return full_.empty() ? 0 : full_.back().lastX;
}

std::vector<SummaryPoint> SeriesSummary::envelope() const {
    std::vector<SummaryPoint> out;
    out.reserve(2 * (full_.size() + 1));
    const auto add = [&out](const SummaryBucket& b) {
        if (b.minX == b.maxX) {
            out.push_back({b.minX, b.minY});
        } else if (b.minX < b.maxX) {
            out.push_back({b.minX, b.minY});
            out.push_back({b.maxX, b.maxY});
        } else {
            out.push_back({b.maxX, b.maxY});
            out.push_back({b.minX, b.minY});
        }
    };
    for (const SummaryBucket& b : full_) add(b);
    if (open_.count > 0) add(open_);
    return out;
}

}  // namespace crawlerlab

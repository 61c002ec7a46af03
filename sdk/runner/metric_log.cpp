// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/metric_log.h"

#include <algorithm>

namespace crawlerlab {

void MetricCurves::clear() {
    for (SeriesSummary* s : {&movingAverage, &cumulative, &residual, &epsilon, &episodeReturn, &episodeLength})
        s->clear();
}

MetricLog::MetricLog(int window, long long capacity)
    : window_(std::max(1, window)), inverseWindow_(1.0 / window_), capacity_(capacity) {}

void MetricLog::clear() {
    for (auto& batch : batches_) {
        batch.clear();
        spare_.push_back(std::move(batch));
    }
    batches_.clear();
    rowCount_ = 0;
    recent_.clear();
    recentNext_ = 0;
    recentSum_ = 0;
    steps_ = 0;
    cumulative_ = 0;
    movingAverage_ = 0;
    episodes_.clear();
    curves_.clear();
    episodeStart_ = 0;
    episodeReturn_ = 0;
}

const StepMetrics& MetricLog::addStep(core::StateId state, int action, core::Value reward, core::Value epsilon,
                                      core::Value residual) {
    ++steps_;
    cumulative_ += reward;
    episodeReturn_ += reward;
    // A ring of the last `window_` rewards; an index that wraps, not a modulo, since this runs every step.
    if (recent_.size() < static_cast<size_t>(window_)) {
        recent_.push_back(reward);
    } else {
        recentSum_ -= recent_[recentNext_];
        recent_[recentNext_] = reward;
    }
    recentNext_ = recentNext_ + 1 == static_cast<size_t>(window_) ? 0 : recentNext_ + 1;
    recentSum_ += reward;
    movingAverage_ = recent_.size() == static_cast<size_t>(window_) ? recentSum_ * inverseWindow_
                                                                    : recentSum_ / static_cast<double>(recent_.size());
    std::vector<StepMetrics>& batch = batches_.empty() ? openBatch() : batches_.back();
    batch.push_back({steps_, state, action, reward, cumulative_, movingAverage_, epsilon, residual});
    const double x = static_cast<double>(steps_);
    curves_.movingAverage.add(x, movingAverage_);
    curves_.cumulative.add(x, cumulative_);
    curves_.residual.add(x, residual);
    curves_.epsilon.add(x, epsilon);
    if (static_cast<long long>(++rowCount_) > capacity_) trim();
    return batch.back();
}

std::vector<StepMetrics>& MetricLog::openBatch() {
    if (batches_.empty()) {
        batches_.emplace_back();
        if (!spare_.empty()) {
            batches_.back().swap(spare_.back());
            spare_.pop_back();
        } else {
            batches_.back().reserve(4096);
        }
    }
    return batches_.back();
}

void MetricLog::pushRow(const StepMetrics& row) {
    openBatch().push_back(row);
    if (static_cast<long long>(++rowCount_) > capacity_) trim();
}

void MetricLog::trim() {
    // Drop whole old batches while the rest still holds `capacity_` rows.
    while (batches_.size() > 1 && static_cast<long long>(rowCount_ - batches_.front().size()) >= capacity_) {
        rowCount_ -= batches_.front().size();
        batches_.front().clear();
        spare_.push_back(std::move(batches_.front()));
        batches_.erase(batches_.begin());
    }
}

std::vector<StepMetrics> MetricLog::stepRows() const {
    std::vector<StepMetrics> out;
    out.reserve(rowCount_);
    for (const auto& batch : batches_) out.insert(out.end(), batch.begin(), batch.end());
    return out;
}

void MetricLog::moveRowsTo(MetricLog& target) {
    if (!batches_.empty() && !batches_.back().empty()) {
        std::vector<StepMetrics> batch;
        batch.swap(batches_.back());
        batches_.clear();
        target.rowCount_ += batch.size();
        target.batches_.push_back(std::move(batch));
        target.trim();
        // Take a recycled batch back, so the next steps write into memory already touched.
        if (!target.spare_.empty()) {
            spare_.push_back(std::move(target.spare_.back()));
            target.spare_.pop_back();
        }
    }
    rowCount_ = 0;
    target.steps_ = steps_;
    target.cumulative_ = cumulative_;
    target.movingAverage_ = movingAverage_;
    for (size_t i = target.episodes_.size(); i < episodes_.size(); ++i) target.episodes_.push_back(episodes_[i]);
}

void MetricLog::endEpisode() {
    const long long length = steps_ - episodeStart_;
    episodes_.push_back({static_cast<long long>(episodes_.size()) + 1, steps_, length, episodeReturn_});
    const double episode = static_cast<double>(episodes_.size());
    curves_.episodeReturn.add(episode, episodeReturn_);
    curves_.episodeLength.add(episode, static_cast<double>(length));
    episodeStart_ = steps_;
    episodeReturn_ = 0;
}

std::vector<StepMetrics> MetricLog::stepsAfter(long long after) const {
    std::vector<StepMetrics> out;
    for (const auto& batch : batches_) {
        if (batch.empty() || batch.back().step <= after) continue;
        // Rows are consecutive steps, so the first one wanted is found by arithmetic.
        const long long skip = std::max(0LL, after - batch.front().step + 1);
        out.insert(out.end(), batch.begin() + static_cast<long>(skip), batch.end());
    }
    return out;
}

}  // namespace crawlerlab

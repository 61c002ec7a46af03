// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a run records for the charts and the CSV exports: one row per step
// and one per episode. Derived series (cumulative and moving-average reward)
// are stored too, so every reader sees the same numbers the runner saw.
#include <vector>

#include "core/types.h"
#include "sdk/runner/series_summary.h"
#include "sdk/sdk_export.h"

namespace crawlerlab {

struct StepMetrics {
    long long step;       ///< 1-based
    core::StateId state;  ///< where the action was taken
    int action;
    core::Value reward;
    double cumulative;     ///< reward summed since the run's reset
    double movingAverage;  ///< mean reward of the last `window` steps
    core::Value epsilon;   ///< exploration rate the action was chosen with
    core::Value residual;  ///< the agent's Bellman residual after learning
};

struct EpisodeMetrics {
    long long episode;  ///< 1-based
    long long endStep;  ///< the step that ended it
    long long length;   ///< steps in the episode
    double episodeReturn;
};

/**
 * The whole run's learning curves in bounded memory, min and max per bucket (series_summary.h): every step's
 * moving average, cumulative reward, residual and ε by step, and every episode's return and length by episode.
 * Unlike the step rows they are never trimmed, so a chart of a run of millions of steps shows it from step 1.
 */
struct CRAWLERLAB_SDK_EXPORT MetricCurves {
    SeriesSummary movingAverage, cumulative, residual, epsilon;
    SeriesSummary episodeReturn, episodeLength;
    void clear();
};

class CRAWLERLAB_SDK_EXPORT MetricLog {
public:
    /**
     * `window`: steps in the moving average; `capacity`: at least this many of the newest step rows are
     * kept, older ones are dropped in whole batches.
     */
    explicit MetricLog(int window = 50, long long capacity = 100000);

    void clear();

    /** Records one step; returns the row as stored (with the derived columns). */
    const StepMetrics& addStep(core::StateId state, int action, core::Value reward, core::Value epsilon,
                               core::Value residual);
    void endEpisode();

    long long steps() const { return steps_; }
    double cumulative() const { return cumulative_; }
    double movingAverage() const { return movingAverage_; }
    const std::vector<EpisodeMetrics>& episodes() const { return episodes_; }
    /** Every step and episode so far as learning curves, also those whose rows were dropped or moved on. */
    const MetricCurves& curves() const { return curves_; }
    /** Gives `target` this log's curves (the runner does so when it publishes, not at every hand-over). */
    void copyCurvesTo(MetricLog& target) const { target.curves_ = curves_; }

    /** The step rows kept, oldest first; the first one's `step` tells where they begin. */
    std::vector<StepMetrics> stepRows() const;
    size_t rowCount() const { return rowCount_; }

    /** Calls `visit` with each step row kept, oldest first, without copying them. */
    template <class Visit>
    void forEachStep(Visit&& visit) const {
        for (const auto& batch : batches_)
            for (const StepMetrics& row : batch) visit(row);
    }

    /**
     * Moves this log's step rows to the end of `target` (this log keeps its
     * totals and forgets the rows), and copies the episodes `target` lacks.
     * The runner publishes its log this way: every row is stored once.
     */
    void moveRowsTo(MetricLog& target);

    /** Rows with step > `after`, for views that append what is new. */
    std::vector<StepMetrics> stepsAfter(long long after) const;

    int window() const { return window_; }

private:
    void pushRow(const StepMetrics& row);
    std::vector<StepMetrics>& openBatch();
    void trim();

    int window_;
    double inverseWindow_;  ///< a multiply per step instead of a divide, once the window is full
    long long capacity_;
    // Rows in batches, oldest first; the last batch is the open one. A publish
    // hands a whole batch over and old batches are recycled, so no row is
    // copied after it is written and no memory is touched for the first time
    // once the log is full.
    std::vector<std::vector<StepMetrics>> batches_;
    std::vector<std::vector<StepMetrics>> spare_;
    size_t rowCount_ = 0;
    std::vector<core::Value> recent_;  ///< ring of the last `window_` rewards
    size_t recentNext_ = 0;            ///< where the next reward goes in recent_
    double recentSum_ = 0;
    long long steps_ = 0;
    double cumulative_ = 0;
    double movingAverage_ = 0;
    std::vector<EpisodeMetrics> episodes_;
    MetricCurves curves_;
    long long episodeStart_ = 0;
    double episodeReturn_ = 0;
};

}  // namespace crawlerlab

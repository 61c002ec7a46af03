// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The live learning curves: reward per step (moving average), cumulative reward, episode return and
// length (episodic worlds), the Bellman residual (log scale) and ε. They draw the runner's curves of the whole
// run (sdk/runner/series_summary.h: min and max per bucket, so a run of millions of steps is seen from step 1
// with every spike), a few times a second while the panel is visible, and at once when the run stops. Axes
// carry nice numbers with k and M (app/charts/nice_axis.h).
#include <QElapsedTimer>
#include <QHash>
#include <QWidget>
#include <array>

#include "sdk/runner/metric_log.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
QT_END_NAMESPACE

namespace crawlerlab {
class Runner;
}

namespace crawlerlab::gui {

class LearningCurvesPanel : public QWidget {
    Q_OBJECT

public:
    enum Chart { Reward, Cumulative, Episodes, Residual, Epsilon, ChartCount };

    explicit LearningCurvesPanel(QWidget* parent = nullptr);
    ~LearningCurvesPanel() override;

    /** Forgets every point: a new run starts. */
    void clear();
    /**
     * Called every frame with the runner's counters; when `force`, or when the panel is visible and enough time
     * has passed, takes the runner's curves (Runner::curves) and redraws. Fewer steps than seen: a new run.
     */
    void pull(const Runner& runner, long long steps, long long episodes, bool force = false);

    /**
     * The steps and episodes of the run before the runner's first (a reopened session's): the curves are drawn
     * at the session's own step and episode numbers, from the step it was reopened at.
     */
    void setEarlierCounts(long long steps, long long episodes);
    long long earlierSteps() const { return earlierSteps_; }
    /** Steps and episodes the curves drawn cover. */
    long long stepsSeen() const { return curves_.cumulative.samples(); }
    long long episodesSeen() const { return curves_.episodeReturn.samples(); }
    /** Points drawn in `chart`'s first series. */
    int pointCount(Chart chart) const;
    QChart* chart(Chart chart) const { return charts_[chart]; }
    QChartView* view(Chart chart) const { return views_[chart]; }
    /** The file-name part of `chart` in exports: "reward", "cumulative", ... */
    static QString chartKey(Chart chart);

    /** The titles an export gives `chart`'s axes, in the order of its axes: x, y (and a second y). */
    QStringList axisTitles(Chart chart) const;
    /**
     * Whether the cumulative reward is a distance in encoder counts (a crawler's reward, as the Robot dock
     * counts it): the chart is titled "Distance (counts)" then, "Cumulative reward" otherwise.
     */
    void setDistanceInCounts(bool counts);
    /**
     * Writes `chart` as shown to `path` (.png, .svg or .pdf) with app/charts' exporter, with its long title,
     * axis titles and fonts larger than the dock's; false and `error`.
     */
    bool exportChart(Chart chart, const QString& path, QString* error);

private:
    void redraw();
    void addChart(Chart chart, const QString& title, const QString& longTitle, bool logScale);
    /** The x axis from `xMin` to `xMax`, the y axis around the data: both with nice ticks. */
    static void fitAxes(QChart* chart, double xMin, double xMax, double low, double high);
    /** As many y ticks as the chart's plot is high enough to label without eliding. */
    static int yTickCount(const QChart* chart);
    /** As many x ticks as labels like "1.5M" fit side by side in the plot's width (2 to 4). */
    static int xTickCount(const QChart* chart);

    std::array<QChart*, ChartCount> charts_{};
    std::array<QChartView*, ChartCount> views_{};
    std::array<QLineSeries*, ChartCount> series_{};
    std::array<QString, ChartCount> longTitles_;
    QHash<const QChart*, int> tickCounts_;  ///< the tick counts (y, x) each chart was last fitted for
    QLineSeries* lengthSeries_ = nullptr;   ///< episode length, on the episode chart's right axis
    MetricCurves curves_;                   ///< what is drawn: the runner's curves at the last redraw
    long long stepsWanted_ = 0;
    long long episodesWanted_ = 0;
    bool dirty_ = false;
    bool distanceInCounts_ = true;
    bool exporting_ = false;  ///< an export lays the chart out at its own size: the ticks stay the window's
    long long earlierSteps_ = 0;
    long long earlierEpisodes_ = 0;
    QElapsedTimer sinceRedraw_;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The live learning curves: reward per step (moving average), cumulative reward, episode return and
// length (episodic worlds), the Bellman residual (log scale) and ε, fed from the runner's metric log. The
// window's frame timer calls pull(); the rows are downsampled as they arrive (CurveBuffer) and the charts are
// redrawn a few times a second, only while the panel is visible, so a long full-speed run stays cheap.
#include <QElapsedTimer>
#include <QWidget>
#include <array>

#include "app/gui/run/curve_buffer.h"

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
     * Takes the runner's new rows (Runner::stepsAfter) and, when `force` or enough time has passed, redraws.
     * `steps` and `episodes` are the runner's counters; fewer steps than seen means the run was reset.
     */
    void pull(const Runner& runner, long long steps, long long episodes, bool force = false);

    /** Steps and episodes taken in so far. */
    long long stepsSeen() const { return lastStep_; }
    long long episodesSeen() const { return episodesSeen_; }
    /** Points drawn in `chart`'s first series (after downsampling). */
    int pointCount(Chart chart) const;
    QChart* chart(Chart chart) const { return charts_[chart]; }
    QChartView* view(Chart chart) const { return views_[chart]; }
    /** The file-name part of `chart` in exports: "reward", "cumulative", ... */
    static QString chartKey(Chart chart);

    /** Writes `chart` to `path` (.png, .svg or .pdf) with app/charts' exporter; false and `error` on failure. */
    bool exportChart(Chart chart, const QString& path, QString* error);

    static constexpr int kMaxPoints = 2000;

private:
    void redraw();
    void addChart(Chart chart, const QString& title, const QString& yTitle, bool logScale);

    std::array<QChart*, ChartCount> charts_{};
    std::array<QChartView*, ChartCount> views_{};
    std::array<QLineSeries*, ChartCount> series_{};
    QLineSeries* lengthSeries_ = nullptr;  ///< episode length, on the episode chart's right axis
    CurveBuffer reward_{kMaxPoints}, cumulative_{kMaxPoints}, residual_{kMaxPoints}, epsilon_{kMaxPoints};
    CurveBuffer returns_{kMaxPoints}, lengths_{kMaxPoints};
    long long lastStep_ = 0;
    long long episodesSeen_ = 0;
    long long episodesWanted_ = 0;
    bool dirty_ = false;
    QElapsedTimer sinceRedraw_, sinceEpisodes_;
};

}  // namespace crawlerlab::gui

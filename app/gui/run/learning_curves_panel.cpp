// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/learning_curves_panel.h"

#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/charts/chart_export.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

namespace {
// Five charts redrawn 4 times a second cost far less than the value table's 40 frames.
const int kRedrawMs = 250;
// The whole log is copied for its episodes: at most twice a second.
const int kEpisodesMs = 500;
// The log axis cannot show 0: a converged residual is drawn at this floor.
const double kResidualFloor = 1e-6;
const QSize kExportSize(900, 560);

// Five charts share a dock a third of the window high: small labels, so none is elided.
void useSmallFonts(QChart* chart) {
    QFont title = chart->titleFont();
    title.setPointSizeF(9);
    title.setBold(true);
    chart->setTitleFont(title);
    QFont labels = chart->font();
    labels.setPointSizeF(7.5);
    for (QAbstractAxis* axis : chart->axes()) {
        axis->setLabelsFont(labels);
        axis->setTitleFont(labels);
    }
    chart->legend()->setFont(labels);
}

void fitAxes(QChart* chart, double xMax, double low, double high, QAbstractAxis* yAxis = nullptr) {
    const QList<QAbstractAxis*> xs = chart->axes(Qt::Horizontal);
    if (!xs.isEmpty()) xs.front()->setRange(0, std::max(1.0, xMax));
    QAbstractAxis* y = yAxis ? yAxis : chart->axes(Qt::Vertical).value(0);
    if (auto* log = qobject_cast<QLogValueAxis*>(y)) {
        log->setRange(std::max(kResidualFloor, low) / 2, std::max(kResidualFloor * 10, high) * 2);
        return;
    }
    // A flat line (a constant ε) gets a band around it, not a range of a millionth.
    const double margin = high - low > 1e-6 ? (high - low) * 0.05 : std::max(0.01, std::fabs(high) * 0.1);
    if (y) y->setRange(low - margin, high + margin);
}
}  // namespace

LearningCurvesPanel::LearningCurvesPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    addChart(Reward, tr("Reward per step (moving average) by step"), QString(), false);
    addChart(Cumulative, tr("Cumulative reward (distance) by step"), QString(), false);
    addChart(Episodes, tr("Episode return and length"), QString(), false);
    addChart(Residual, tr("Bellman residual by step (log scale)"), QString(), true);
    addChart(Epsilon, tr("Exploration rate ε by step"), QString(), false);
    series_[Episodes]->setName(tr("return"));
    lengthSeries_ = new QLineSeries(charts_[Episodes]);
    lengthSeries_->setName(tr("length"));
    charts_[Episodes]->addSeries(lengthSeries_);
    auto* lengthAxis = new QValueAxis(charts_[Episodes]);
    lengthAxis->setLabelFormat(QStringLiteral("%d"));
    charts_[Episodes]->addAxis(lengthAxis, Qt::AlignRight);
    lengthSeries_->attachAxis(charts_[Episodes]->axes(Qt::Horizontal).front());
    lengthSeries_->attachAxis(lengthAxis);
    charts_[Episodes]->legend()->setVisible(true);
    charts_[Episodes]->legend()->setAlignment(Qt::AlignBottom);
    for (QChart* chart : charts_) useSmallFonts(chart);
    for (int i = 0; i < ChartCount; ++i) layout->addWidget(views_[i], i / 3, i % 3);
    setMinimumSize(480, 280);
    sinceRedraw_.start();
    sinceEpisodes_.start();
}

LearningCurvesPanel::~LearningCurvesPanel() = default;

void LearningCurvesPanel::addChart(Chart which, const QString& title, const QString& yTitle, bool logScale) {
    auto* chart = new QChart();
    chart->setTitle(title);
    chart->legend()->setVisible(false);
    chart->setMargins(QMargins(2, 2, 2, 2));
    auto* x = new QValueAxis(chart);
    x->setLabelFormat(QStringLiteral("%d"));
    x->setTickCount(4);
    QAbstractAxis* y = nullptr;
    if (logScale) {
        auto* log = new QLogValueAxis(chart);
        log->setLabelFormat(QStringLiteral("%.0e"));
        log->setBase(100);  // a label every two decades: eight decades fit in a small chart
        log->setMinorTickCount(0);
        y = log;
    } else {
        y = new QValueAxis(chart);
    }
    if (!yTitle.isEmpty()) y->setTitleText(yTitle);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    auto* series = new QLineSeries(chart);
    series->setPen(QPen(QColor(0, 114, 178), 2));
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
    if (logScale) series->append(1, 1);  // a log axis needs a positive point to lay out; replaced at the first pull
    auto* view = new QChartView(chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(160, 120);
    charts_[which] = chart;
    series_[which] = series;
    views_[which] = view;
}

QString LearningCurvesPanel::chartKey(Chart chart) {
    static const char* const kKeys[] = {"reward", "cumulative", "episodes", "residual", "epsilon"};
    return QString::fromLatin1(kKeys[chart]);
}

void LearningCurvesPanel::clear() {
    for (CurveBuffer* b : {&reward_, &cumulative_, &residual_, &epsilon_, &returns_, &lengths_}) b->clear();
    lastStep_ = episodesSeen_ = episodesWanted_ = 0;
    dirty_ = true;
    redraw();
}

void LearningCurvesPanel::pull(const Runner& runner, long long steps, long long episodes, bool force) {
    if (steps < lastStep_) clear();
    if (steps > lastStep_) {
        for (const StepMetrics& row : runner.stepsAfter(lastStep_)) {
            const double x = static_cast<double>(row.step);
            reward_.add(x, row.movingAverage);
            cumulative_.add(x, row.cumulative);
            residual_.add(x, std::max(kResidualFloor, static_cast<double>(row.residual)));
            epsilon_.add(x, row.epsilon);
            lastStep_ = row.step;
        }
        dirty_ = true;
    }
    episodesWanted_ = episodes;
    if (episodesWanted_ > episodesSeen_ && (force || sinceEpisodes_.elapsed() >= kEpisodesMs)) {
        // Runner::metrics() copies the whole log: only when an episode ended, and not every frame.
        const MetricLog log = runner.metrics();
        for (const EpisodeMetrics& e : log.episodes()) {
            if (e.episode <= episodesSeen_) continue;
            returns_.add(static_cast<double>(e.episode), e.episodeReturn);
            lengths_.add(static_cast<double>(e.episode), static_cast<double>(e.length));
            episodesSeen_ = e.episode;
        }
        sinceEpisodes_.restart();
        dirty_ = true;
    }
    if (dirty_ && (force || (isVisible() && sinceRedraw_.elapsed() >= kRedrawMs))) redraw();
}

void LearningCurvesPanel::redraw() {
    sinceRedraw_.restart();
    dirty_ = false;
    const double last = static_cast<double>(lastStep_);
    const std::pair<Chart, CurveBuffer*> steps[] = {
        {Reward, &reward_}, {Cumulative, &cumulative_}, {Residual, &residual_}, {Epsilon, &epsilon_}};
    for (const auto& [chart, buffer] : steps) {
        series_[chart]->replace(buffer->points());
        fitAxes(charts_[chart], last, buffer->minY(), buffer->maxY());
    }
    series_[Episodes]->replace(returns_.points());
    lengthSeries_->replace(lengths_.points());
    const double episodes = static_cast<double>(episodesSeen_);
    fitAxes(charts_[Episodes], episodes, returns_.minY(), returns_.maxY());
    const QList<QAbstractAxis*> ys = charts_[Episodes]->axes(Qt::Vertical);
    if (ys.size() > 1) ys[1]->setRange(0, std::max(1.0, lengths_.maxY() * 1.05));
    for (QAbstractAxis* axis : charts_[Episodes]->axes()) axis->setLabelsVisible(episodesSeen_ > 0);
    charts_[Episodes]->setTitle(episodesSeen_ > 0 || episodesWanted_ > 0
                                    ? tr("Episode return (left) and length (right) by episode")
                                    : tr("Episodes: none, a continuing task"));
}

int LearningCurvesPanel::pointCount(Chart chart) const {
    return static_cast<int>(series_[chart]->count());
}

bool LearningCurvesPanel::exportChart(Chart chart, const QString& path, QString* error) {
    redraw();
    QChart* c = charts_[chart];
    const QRectF geometry = c->geometry();
    const bool ok = charts::exportChart(c, path, kExportSize, error);
    // The exporter lays the chart out at its own size; the view gets it back as it was.
    c->setGeometry(geometry);
    return ok;
}

}  // namespace crawlerlab::gui

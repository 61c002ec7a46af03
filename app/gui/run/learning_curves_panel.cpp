// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/learning_curves_panel.h"

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QGridLayout>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "app/charts/chart_export.h"
#include "app/charts/nice_axis.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

namespace {
// Five charts redrawn 4 times a second cost far less than the value table's 40 frames.
const int kRedrawMs = 250;
// The log axis cannot show 0: a converged residual is drawn at this floor.
const double kResidualFloor = 1e-6;
// The log axis' range stays within 1e-250 to 1e280: its powers of the base (up to 1e29) are finite doubles.
const double kMostDecades = 250;
const QSize kExportSize(900, 560);
// The lines' colours (Okabe and Ito's blue and orange, told apart also by the colour-blind).
const QColor kReturnColour(0, 114, 178);
const QColor kLengthColour(230, 159, 0);
// An exported chart is read on a slide or a page: twice the dock's sizes.
const double kExportTitlePoints = 15;
const double kExportLabelPoints = 12;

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

// `summary`'s points `shift` further right (the steps before the runner's first), none below `floor`. A value
// that is no longer finite (the step a run failed at) is left out: Qt Charts' log axis recursed without end on
// an infinite range, and no line can be drawn to infinity.
QList<QPointF> pointsOf(const SeriesSummary& summary, double shift, double floor = -HUGE_VAL) {
    QList<QPointF> points;
    for (const SummaryPoint& p : summary.envelope())
        if (std::isfinite(p.y)) points.append(QPointF(p.x + shift, std::max(floor, p.y)));
    return points;
}

// The lowest and highest y of `points`, or 0 and 0 for none: what an axis is fitted around.
std::pair<double, double> yRangeOf(const QList<QPointF>& points) {
    if (points.isEmpty()) return {0, 0};
    double low = points.front().y(), high = low;
    for (const QPointF& p : points) {
        low = std::min(low, p.y());
        high = std::max(high, p.y());
    }
    return {low, high};
}

}  // namespace

int LearningCurvesPanel::yTickCount(const QChart* chart) {
    // Qt Charts gives each label of a vertical axis its share of the plot's height and elides a label that does
    // not fit it to "…": on a projector's small dock, fewer ticks that can be read.
    const QAbstractAxis* y = chart->axes(Qt::Vertical).value(0);
    const double line = QFontMetricsF(y ? y->labelsFont() : chart->font()).height() + 6;
    return std::clamp(static_cast<int>(chart->plotArea().height() / (1.6 * line)), 2, 5);
}

int LearningCurvesPanel::xTickCount(const QChart* chart) {
    // The same for a horizontal axis: each label gets its share of the plot's width. A chart with an axis on
    // either side (the episodes') has the narrowest plot.
    const QAbstractAxis* x = chart->axes(Qt::Horizontal).value(0);
    const QFontMetricsF metrics(x ? x->labelsFont() : chart->font());
    const double label = metrics.horizontalAdvance(QStringLiteral("00.0M")) + 8;
    return std::clamp(static_cast<int>(chart->plotArea().width() / label), 2, 4);
}

void LearningCurvesPanel::fitAxes(QChart* chart, double xMin, double xMax, double low, double high) {
    if (auto* x = qobject_cast<QCategoryAxis*>(chart->axes(Qt::Horizontal).value(0)))
        charts::showTicks(x, charts::niceTicks(xMin, std::max(xMin + 1, xMax), xTickCount(chart),
                                               /*wholeNumbers=*/true));
    QAbstractAxis* y = chart->axes(Qt::Vertical).value(0);
    if (auto* log = qobject_cast<QLogValueAxis*>(y)) {
        // A label at every power of the base, and the range from one such power to another: a base of as many
        // decades as keep the labels within what the plot's height can show whole (a residual from 100 down to
        // the floor is eight decades, and a label is about 12 pixels high).
        // Decades within a double's range whatever the data (a float residual is below 1e39): a power of the
        // base beyond it would be infinite, and the axis never settles on an infinite range.
        const double bottom = std::clamp(std::log10(std::max(kResidualFloor, low)), -kMostDecades, kMostDecades);
        const double top = std::clamp(std::log10(std::max(kResidualFloor * 10, high)), bottom + 1, kMostDecades + 1);
        const double line = QFontMetricsF(log->labelsFont()).height() + 1;
        // Three at the least: a range across 1 has a label below, at and above it whatever the base.
        const int labels = std::max(3, static_cast<int>(chart->plotArea().height() / line));
        double perLabel = 1, first = 0, last = 0;
        for (; perLabel < 30; ++perLabel) {
            first = std::floor(bottom / perLabel) * perLabel;
            last = std::ceil(top / perLabel) * perLabel;
            if ((last - first) / perLabel + 1 <= labels) break;
        }
        log->setBase(std::pow(10.0, perLabel));
        log->setRange(std::pow(10.0, first), std::pow(10.0, last));
        return;
    }
    if (auto* category = qobject_cast<QCategoryAxis*>(y))
        charts::showTicks(category, charts::niceTicks(low, high, yTickCount(chart)));
}

LearningCurvesPanel::LearningCurvesPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QGridLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    // Short titles fit a third of a projector's width; the long ones are the tooltips and the exports' titles.
    addChart(Reward, tr("Mean reward per step"), tr("Reward per step (moving average) by step"), false);
    addChart(Cumulative, QString(), QString(), false);
    setDistanceInCounts(true);
    addChart(Episodes, tr("Episodes"), tr("Episode return and length"), false);
    addChart(Residual, tr("Bellman residual (log)"), tr("Bellman residual by step (log scale)"), true);
    addChart(Epsilon, tr("Exploration rate ε"), tr("Exploration rate ε by step"), false);
    series_[Episodes]->setName(tr("return"));
    lengthSeries_ = new QLineSeries(charts_[Episodes]);
    lengthSeries_->setName(tr("length"));
    charts_[Episodes]->addSeries(lengthSeries_);
    auto* lengthAxis = new QCategoryAxis(charts_[Episodes]);
    charts_[Episodes]->addAxis(lengthAxis, Qt::AlignRight);
    lengthSeries_->attachAxis(charts_[Episodes]->axes(Qt::Horizontal).front());
    lengthSeries_->attachAxis(lengthAxis);
    // No legend in the dock: below a chart a sixth of a projector high it left the plot no height for two
    // labels, and every label became "…". Each axis's labels are in its line's colour instead (return blue on
    // the left, length orange on the right), as the tooltip says; an export has room for the legend.
    lengthSeries_->setPen(QPen(kLengthColour, 2));
    charts_[Episodes]->axes(Qt::Vertical).front()->setLabelsBrush(kReturnColour);
    lengthAxis->setLabelsBrush(kLengthColour);
    charts_[Episodes]->legend()->setAlignment(Qt::AlignBottom);
    for (QChart* chart : charts_) useSmallFonts(chart);
    for (int i = 0; i < ChartCount; ++i) layout->addWidget(views_[i], i / 3, i % 3);
    // Two rows of charts under the table on a 1024x768 projector, German run controls in two lines included.
    setMinimumSize(480, 216);
    sinceRedraw_.start();
    redraw();
}

LearningCurvesPanel::~LearningCurvesPanel() = default;

void LearningCurvesPanel::setDistanceInCounts(bool counts) {
    distanceInCounts_ = counts;
    // On a crawler the reward is the encoder's count of the body's travel: the Robot dock's "distance … counts".
    charts_[Cumulative]->setTitle(counts ? tr("Distance (counts)") : tr("Cumulative reward"));
    longTitles_[Cumulative] =
        counts ? tr("Cumulative reward by step: the distance in encoder counts") : tr("Cumulative reward by step");
    views_[Cumulative]->setToolTip(longTitles_[Cumulative]);
}

void LearningCurvesPanel::addChart(Chart which, const QString& title, const QString& longTitle, bool logScale) {
    auto* chart = new QChart();
    chart->setTitle(title);
    longTitles_[which] = longTitle;
    chart->legend()->setVisible(false);
    chart->setMargins(QMargins(2, 2, 2, 2));
    auto* x = new QCategoryAxis(chart);
    QAbstractAxis* y = nullptr;
    if (logScale) {
        auto* log = new QLogValueAxis(chart);
        log->setLabelFormat(QStringLiteral("%.0e"));
        log->setBase(100);  // a label every two decades: eight decades fit in a small chart
        log->setMinorTickCount(0);
        y = log;
    } else {
        y = new QCategoryAxis(chart);
    }
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    auto* series = new QLineSeries(chart);
    series->setPen(QPen(kReturnColour, 2));
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
    auto* view = new QChartView(chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(150, 100);
    view->setToolTip(longTitle);
    // A dock made taller or shorter gets as many y ticks as can be read, drawn at once (not at the next run step).
    connect(chart, &QChart::plotAreaChanged, this, [this, chart] {
        // An export shows the numbers the window shows: ticks refitted to its larger plot, while it is laid out,
        // were elided to "…" (the axis had been sized for the window's labels) and gave ε another range.
        if (exporting_) return;
        const int count = yTickCount(chart) * 10 + xTickCount(chart);
        if (count == tickCounts_.value(chart)) return;
        tickCounts_.insert(chart, count);
        QTimer::singleShot(0, this, [this] { redraw(); });
    });
    charts_[which] = chart;
    series_[which] = series;
    views_[which] = view;
}

QString LearningCurvesPanel::chartKey(Chart chart) {
    static const char* const kKeys[] = {"reward", "cumulative", "episodes", "residual", "epsilon"};
    return QString::fromLatin1(kKeys[chart]);
}

void LearningCurvesPanel::clear() {
    curves_.clear();
    stepsWanted_ = episodesWanted_ = 0;
    dirty_ = false;
    redraw();
}

void LearningCurvesPanel::setEarlierCounts(long long steps, long long episodes) {
    if (steps == earlierSteps_ && episodes == earlierEpisodes_) return;
    earlierSteps_ = steps;
    earlierEpisodes_ = episodes;
    redraw();
}

void LearningCurvesPanel::pull(const Runner& runner, long long steps, long long episodes, bool force) {
    if (steps < stepsWanted_ || steps < stepsSeen()) clear();
    stepsWanted_ = steps;
    episodesWanted_ = episodes;
    if (steps != stepsSeen() || episodes != episodesSeen()) dirty_ = true;
    if (!dirty_) return;
    // The first steps of a run are drawn at once, later ones a few times a second.
    const bool due = isVisible() && (stepsSeen() == 0 || sinceRedraw_.elapsed() >= kRedrawMs);
    if (!force && !due) return;
    curves_ = runner.curves();
    dirty_ = false;
    redraw();
}

void LearningCurvesPanel::redraw() {
    sinceRedraw_.restart();
    const double first = static_cast<double>(earlierSteps_);
    const double last = first + curves_.cumulative.lastX();
    const std::pair<Chart, const SeriesSummary*> steps[] = {{Reward, &curves_.movingAverage},
                                                            {Cumulative, &curves_.cumulative},
                                                            {Residual, &curves_.residual},
                                                            {Epsilon, &curves_.epsilon}};
    for (const auto& [chart, summary] : steps) {
        const double floor = chart == Residual ? kResidualFloor : -HUGE_VAL;
        const QList<QPointF> points = pointsOf(*summary, first, floor);
        series_[chart]->replace(points);
        // Around the points drawn, not the summary's extremes, which may be the infinity left out.
        const auto [low, high] = yRangeOf(points);
        fitAxes(charts_[chart], first, last, low, high);
    }
    const double firstEpisode = static_cast<double>(earlierEpisodes_);
    const QList<QPointF> returns = pointsOf(curves_.episodeReturn, firstEpisode);
    const QList<QPointF> lengths = pointsOf(curves_.episodeLength, firstEpisode);
    series_[Episodes]->replace(returns);
    lengthSeries_->replace(lengths);
    const long long episodes = episodesSeen();
    const auto [lowReturn, highReturn] = yRangeOf(returns);
    fitAxes(charts_[Episodes], firstEpisode, firstEpisode + static_cast<double>(episodes), lowReturn, highReturn);
    const QList<QAbstractAxis*> ys = charts_[Episodes]->axes(Qt::Vertical);
    if (auto* lengthAxis = qobject_cast<QCategoryAxis*>(ys.value(1)))
        charts::showTicks(lengthAxis, charts::niceTicks(0, std::max(1.0, yRangeOf(lengths).second),
                                                        yTickCount(charts_[Episodes]), /*wholeNumbers=*/true));
    for (QAbstractAxis* axis : charts_[Episodes]->axes()) axis->setLabelsVisible(episodes > 0);
    const bool hasEpisodes = episodes > 0 || episodesWanted_ > 0;
    charts_[Episodes]->setTitle(hasEpisodes ? tr("Episodes: return, length") : tr("No episodes (continuing)"));
    longTitles_[Episodes] = hasEpisodes ? tr("Episode return (left) and length (right) by episode")
                                        : tr("Episodes: none, a continuing task");
    views_[Episodes]->setToolTip(longTitles_[Episodes]);
}

int LearningCurvesPanel::pointCount(Chart chart) const {
    return static_cast<int>(series_[chart]->count());
}

QStringList LearningCurvesPanel::axisTitles(Chart chart) const {
    // In the order of the chart's axes: x, y (and the episode chart's second y, the length).
    switch (chart) {
    case Reward: return {tr("step"), tr("reward per step")};
    case Cumulative: return {tr("step"), distanceInCounts_ ? tr("distance (encoder counts)") : tr("cumulative reward")};
    case Episodes: return {tr("episode"), tr("return"), tr("length (steps)")};
    case Residual: return {tr("step"), tr("Bellman residual")};
    case Epsilon:
    case ChartCount: break;
    }
    return {tr("step"), tr("ε")};
}

bool LearningCurvesPanel::exportChart(Chart chart, const QString& path, QString* error) {
    QChart* c = charts_[chart];
    const QRectF geometry = c->geometry();
    const QString shortTitle = c->title();
    const QFont titleFont = c->titleFont();
    const QFont legendFont = c->legend()->font();
    // A report's chart has room to say what it shows, with axis titles and fonts that read on a printed page.
    c->setTitle(longTitles_[chart]);
    QFont title = titleFont;
    title.setPointSizeF(kExportTitlePoints);
    c->setTitleFont(title);
    QFont labels = c->font();
    labels.setPointSizeF(kExportLabelPoints);
    c->legend()->setFont(labels);
    const QList<QAbstractAxis*> axes = c->axes(Qt::Horizontal) + c->axes(Qt::Vertical);
    const QStringList titles = axisTitles(chart);
    QList<QFont> axisFonts;
    for (int i = 0; i < axes.size(); ++i) {
        axisFonts << axes[i]->labelsFont();
        axes[i]->setLabelsFont(labels);
        axes[i]->setTitleFont(labels);
        axes[i]->setTitleText(titles.value(i));
    }
    const bool legend = c->legend()->isVisible();
    c->legend()->setVisible(chart == Episodes);
    // The last x label is centred on the plot's right edge: half of it in the margin, which at the window's small
    // labels was room enough and at the report's cut "15M" to "15".
    const QMargins margins = c->margins();
    c->setMargins(margins +
                  QMargins(0, 0, qRound(QFontMetricsF(labels).horizontalAdvance(QStringLiteral("00.0M"))), 0));
    exporting_ = true;
    const bool ok = charts::exportChart(c, path, kExportSize, error);
    c->setMargins(margins);
    c->legend()->setVisible(legend);
    // The exporter lays the chart out at its own size; the view gets it back as it was.
    c->setTitle(shortTitle);
    c->setTitleFont(titleFont);
    c->legend()->setFont(legendFont);
    for (int i = 0; i < axes.size(); ++i) {
        axes[i]->setLabelsFont(axisFonts[i]);
        axes[i]->setTitleFont(axisFonts[i]);
        axes[i]->setTitleText(QString());
    }
    c->setGeometry(geometry);
    exporting_ = false;
    return ok;
}

}  // namespace crawlerlab::gui

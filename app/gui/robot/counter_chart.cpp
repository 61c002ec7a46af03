// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/counter_chart.h"

#include <QLineSeries>
#include <QLocale>
#include <QValueAxis>
#include <algorithm>

#include "app/charts/nice_axis.h"

namespace crawlerlab::gui {

namespace {
// At one step per 25 ms this is more than a minute of telemetry; beyond it the oldest points go.
constexpr int kMaxPoints = 3000;
}  // namespace

// The view is made with its chart: QChartView(parent) would make a default chart of its own, which setChart()
// releases without deleting (a leak LeakSanitizer reports for every window).
CounterChart::CounterChart(QWidget* parent) : QChartView(new QChart, parent) {
    QChart* chart = this->chart();
    // Axis labels as the rest of the window writes numbers (German "0,60", "2.000").
    chart->setLocale(QLocale());
    chart->setLocalizeNumbers(true);
    chart->legend()->hide();
    chart->setTitle(tr("Counter c"));
    chart->setMargins(QMargins(2, 2, 2, 2));
    series_ = new QLineSeries(chart);
    chart->addSeries(series_);
    time_ = new QValueAxis(chart);
    time_->setTitleText(tr("seconds"));
    time_->setLabelFormat(QStringLiteral("%.0f"));
    counter_ = new QValueAxis(chart);
    counter_->setLabelFormat(QStringLiteral("%.0f"));
    chart->addAxis(time_, Qt::AlignBottom);
    chart->addAxis(counter_, Qt::AlignLeft);
    series_->attachAxis(time_);
    series_->attachAxis(counter_);
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(160);
    clear();
}

void CounterChart::addPoint(double seconds, int counter) {
    if (series_->count() >= kMaxPoints) series_->removePoints(0, series_->count() - kMaxPoints + 1);
    if (series_->count() == 0) minCounter_ = maxCounter_ = counter;
    series_->append(seconds, counter);
    minCounter_ = std::min<double>(minCounter_, counter);
    maxCounter_ = std::max<double>(maxCounter_, counter);
    const double first = series_->at(0).x();
    showTicks(time_, charts::niceTicks(first, std::max(first + 10, seconds), 5, /*wholeNumbers=*/true));
    // Never a zero-height range when c has not moved yet.
    showTicks(counter_, charts::niceTicks(minCounter_, std::max(minCounter_ + 10, maxCounter_), 5, true));
}

void CounterChart::showTicks(QValueAxis* axis, const charts::AxisTicks& ticks) {
    // The axis' own ticks, evenly spread from end to end, fall on the nice values when the ends are nice:
    // 0 50 100 150, not -26 10 46 82 as from the data's own ends.
    axis->setRange(ticks.low, ticks.high);
    axis->setTickCount(static_cast<int>(ticks.values.size()));
}

void CounterChart::clear() {
    series_->clear();
    minCounter_ = maxCounter_ = 0;
    showTicks(time_, charts::niceTicks(0, 10, 5, true));
    showTicks(counter_, charts::niceTicks(0, 10, 5, true));
}

int CounterChart::pointCount() const {
    return static_cast<int>(series_->count());
}

int CounterChart::lastCounter() const {
    return series_->count() ? static_cast<int>(series_->at(series_->count() - 1).y()) : 0;
}

}  // namespace crawlerlab::gui

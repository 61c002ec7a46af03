// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's distance counter c over time, as the robot panel receives it
// (from telemetry after every step, or from counter reads): the class sees the
// slope steepen as the gait is learned, and flatten when the robot stops.
#include <QChartView>

class QLineSeries;
class QValueAxis;

namespace crawlerlab::charts {
struct AxisTicks;
}

namespace crawlerlab::gui {

class CounterChart : public QChartView {
    Q_OBJECT

public:
    explicit CounterChart(QWidget* parent = nullptr);

    /** Adds c at `seconds` since the chart started; older points are dropped beyond a few thousand. */
    void addPoint(double seconds, int counter);
    void clear();
    int pointCount() const;
    /** The newest point's counter; 0 when empty. */
    int lastCounter() const;
    /** The axis of c, with nice ticks (app/charts/nice_axis.h) like the learning curves'. */
    QValueAxis* counterAxis() const { return counter_; }

private:
    static void showTicks(QValueAxis* axis, const charts::AxisTicks& ticks);

    QLineSeries* series_ = nullptr;
    QValueAxis* time_ = nullptr;
    QValueAxis* counter_ = nullptr;
    double minCounter_ = 0;
    double maxCounter_ = 0;
};

}  // namespace crawlerlab::gui

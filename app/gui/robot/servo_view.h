// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The lab robot's servos in the robot panel: for each AX-12 its position,
// load, supply voltage, temperature and state as the robot last read them
// (GetServoStatus, or the report of a fault), and the bus's fault, timeout and
// retry counts. A value the servo flags as its error (overheating, input
// voltage, overload) is drawn in red. The prototype's hobby servos report
// nothing: the panel hides this view for it.
#include <QGroupBox>

#include "robotlink/servo_status.h"

class QLabel;
class QTableWidget;

namespace crawlerlab::gui {

class ServoView : public QGroupBox {
    Q_OBJECT

public:
    /** The table's rows; each servo is a column (the dock is narrow). */
    enum Row { PositionRow, LoadRow, VoltageRow, TemperatureRow, StateRow, Rows };

    explicit ServoView(QWidget* parent = nullptr);

    void showStatus(const robot::ServoStatus& status);
    void clear();

    QTableWidget* table() const { return table_; }
    /** "Faults 0, bus timeouts 0, retries 0" and the last fault, if any. */
    QString countersText() const;

    /** "Arm (ID 1)", translated. */
    static QString servoName(uint8_t id);
    /** "stalled", ..., translated; empty for none. */
    static QString faultName(uint8_t kind);
    /** The error bits' names, translated, joined by ", "; empty for none. */
    static QString errorNames(uint8_t error);
    /** "Hand (ID 2): overload (overheating)", translated; the fault's own bit is left out (servoErrorsBesideFault). */
    static QString describeFault(uint8_t kind, uint8_t servo, uint8_t error);

private:
    void fitHeight();

    QTableWidget* table_ = nullptr;
    QLabel* counters_ = nullptr;
};

}  // namespace crawlerlab::gui

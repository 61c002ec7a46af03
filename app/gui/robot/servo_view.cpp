// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/servo_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/dynamixel/dynamixel_packet.h"

namespace crawlerlab::gui {

namespace proto = robot::proto;
namespace dxl = core::dynamixel;

ServoView::ServoView(QWidget* parent) : QGroupBox(tr("Servos"), parent) {
    auto* layout = new QVBoxLayout(this);
    table_ = new QTableWidget(Rows, 0, this);
    table_->setVerticalHeaderLabels({tr("Position"), tr("Load"), tr("Voltage"), tr("Temperature"), tr("State")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setFocusPolicy(Qt::NoFocus);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setToolTip(tr("Load: percent of the maximum torque, counter-clockwise positive"));
    counters_ = new QLabel(this);
    counters_->setWordWrap(true);
    layout->addWidget(table_);
    layout->addWidget(counters_);
    clear();
}

QString ServoView::servoName(uint8_t id) {
    // The lab crawler's wiring: ID 1 drives the arm (the first joint), ID 2 the hand.
    if (id == 1) return tr("Arm (ID %1)").arg(id);
    if (id == 2) return tr("Hand (ID %1)").arg(id);
    return tr("Servo %1").arg(id);
}

QString ServoView::faultName(uint8_t kind) {
    switch (static_cast<proto::ServoFaultKind>(kind)) {
    case proto::ServoFaultKind::None: return {};
    case proto::ServoFaultKind::NoAnswer: return tr("no answer");
    case proto::ServoFaultKind::Overload: return tr("overload");
    case proto::ServoFaultKind::Stalled: return tr("stalled");
    case proto::ServoFaultKind::ServoError: return tr("servo error");
    }
    return tr("fault %1").arg(kind);
}

QString ServoView::errorNames(uint8_t error) {
    QStringList names;
    if (error & dxl::ErrorInputVoltage) names << tr("input voltage");
    if (error & dxl::ErrorAngleLimit) names << tr("angle limit");
    if (error & dxl::ErrorOverheating) names << tr("overheating");
    if (error & dxl::ErrorRange) names << tr("range");
    if (error & dxl::ErrorChecksum) names << tr("checksum");
    if (error & dxl::ErrorOverload) names << tr("overload");
    if (error & dxl::ErrorInstruction) names << tr("instruction");
    return names.join(QStringLiteral(", "));
}

QString ServoView::describeFault(uint8_t kind, uint8_t servo, uint8_t error) {
    const QString bits = errorNames(robot::servoErrorsBesideFault(kind, error));
    const QString text = tr("%1: %2").arg(servoName(servo), faultName(kind));
    return bits.isEmpty() ? text : tr("%1 (%2)").arg(text, bits);
}

QString ServoView::countersText() const {
    return counters_->text();
}

void ServoView::clear() {
    table_->setColumnCount(0);
    fitHeight();
    counters_->setText(tr("No servo status yet"));
}

void ServoView::fitHeight() {
    // Tall enough for every row without a scroll bar: the panel around it scrolls instead.
    int height = table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth();
    for (int row = 0; row < table_->rowCount(); ++row) height += table_->verticalHeader()->sectionSize(row);
    table_->setFixedHeight(height);
}

void ServoView::showStatus(const robot::ServoStatus& status) {
    table_->setColumnCount(static_cast<int>(status.servos.size()));
    const QColor alarm(200, 0, 0);
    for (int column = 0; column < table_->columnCount(); ++column) {
        const proto::ServoReading& r = status.servos[static_cast<size_t>(column)];
        const bool answering = (r.flags & proto::ServoAnswering) != 0;
        QString state = !answering                          ? tr("not answering")
                        : !(r.flags & proto::ServoTorqueOn) ? tr("torque off")
                        : (r.flags & proto::ServoMoving)    ? tr("moving")
                                                            : tr("holding");
        if (r.error) state = tr("%1, error: %2").arg(state, errorNames(r.error));
        table_->setHorizontalHeaderItem(column, new QTableWidgetItem(servoName(r.id)));
        const QString cells[Rows] = {
            tr("%1°").arg(QLocale().toString(robot::servoDegrees(r.position), 'f', 1)),
            tr("%1 %").arg(QLocale().toString(robot::servoLoadPercent(r.load), 'f', 1)),
            tr("%1 V").arg(QLocale().toString(r.voltage / 10.0, 'f', 1)),
            tr("%1 °C").arg(r.temperature),
            state,
        };
        // What the servo flags as its error is drawn in red where it shows.
        const bool flagged[Rows] = {(r.error & dxl::ErrorAngleLimit) != 0, (r.error & dxl::ErrorOverload) != 0,
                                    (r.error & dxl::ErrorInputVoltage) != 0, (r.error & dxl::ErrorOverheating) != 0,
                                    !answering || r.error != 0};
        for (int row = 0; row < Rows; ++row) {
            auto* item = new QTableWidgetItem(cells[row]);
            item->setTextAlignment(Qt::AlignCenter);
            item->setToolTip(cells[row]);
            if (flagged[row])
                item->setForeground(alarm);
            else if (!answering)  // a servo that does not answer shows its last reading, greyed
                item->setForeground(table_->palette().color(QPalette::Disabled, QPalette::Text));
            table_->setItem(row, column, item);
        }
    }
    fitHeight();
    QString counters =
        tr("Faults %1, bus timeouts %2, retries %3").arg(status.faults).arg(status.timeouts).arg(status.retries);
    if (status.lastFault)
        counters = tr("%1; last fault: %2")
                       .arg(counters, describeFault(status.lastFault, status.lastFaultServo, status.lastFaultError));
    counters_->setText(counters);
}

}  // namespace crawlerlab::gui

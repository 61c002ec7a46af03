// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robot_servos.h"

#include <QJsonArray>

namespace crawlerlab::cli {

namespace {

namespace proto = core::protocol;

QString fromStd(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

QJsonObject servosJson(const robot::ServoStatus& s) {
    QJsonArray servos;
    for (const proto::ServoReading& r : s.servos)
        servos.append(QJsonObject{{"id", r.id},
                                  {"name", fromStd(robot::servoName(r.id))},
                                  {"answering", (r.flags & proto::ServoAnswering) != 0},
                                  {"torque", (r.flags & proto::ServoTorqueOn) != 0},
                                  {"moving", (r.flags & proto::ServoMoving) != 0},
                                  {"position", r.position},
                                  {"degrees", robot::servoDegrees(r.position)},
                                  {"load_percent", robot::servoLoadPercent(r.load)},
                                  {"volts", r.voltage / 10.0},
                                  {"celsius", r.temperature},
                                  {"error", r.error},
                                  {"errors", fromStd(robot::servoErrorNames(r.error))}});
    return {{"servos", servos},
            {"faults", s.faults},
            {"timeouts", s.timeouts},
            {"retries", s.retries},
            {"last_fault", fromStd(robot::servoFaultName(s.lastFault))},
            {"last_fault_servo", s.lastFaultServo},
            {"last_fault_error", s.lastFaultError}};
}

QString servosText(const robot::ServoStatus& s) {
    QString text;
    for (const proto::ServoReading& r : s.servos) {
        text += QString("%1 (ID %2): %3, position %4 (%5 deg), load %6 %, %7 V, %8 C")
                    .arg(fromStd(robot::servoName(r.id)))
                    .arg(r.id)
                    .arg(!(r.flags & proto::ServoAnswering) ? "not answering"
                         : (r.flags & proto::ServoTorqueOn) ? (r.flags & proto::ServoMoving ? "moving" : "holding")
                                                            : "torque off")
                    .arg(r.position)
                    .arg(robot::servoDegrees(r.position), 0, 'f', 1)
                    .arg(robot::servoLoadPercent(r.load), 0, 'f', 1)
                    .arg(r.voltage / 10.0, 0, 'f', 1)
                    .arg(r.temperature);
        if (r.error) text += QString(", error %1").arg(fromStd(robot::servoErrorNames(r.error)));
        text += "\n";
    }
    text += QString("faults %1, bus timeouts %2, retries %3").arg(s.faults).arg(s.timeouts).arg(s.retries);
    if (s.lastFault)
        text += QString("; last fault: %1")
                    .arg(fromStd(robot::describeServoFault(s.lastFault, s.lastFaultServo, s.lastFaultError)));
    return text + "\n";
}

QString servoFaultLine(const robot::ServoStatus& report) {
    return QString("servo fault: %1 (%2 so far)\n")
        .arg(fromStd(robot::describeServoFault(report.lastFault, report.lastFaultServo, report.lastFaultError)))
        .arg(report.faults);
}

}  // namespace crawlerlab::cli

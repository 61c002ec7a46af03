// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// `robot servos`: the lab robot's servo status as text and as JSON (docs/robot.md, "The laboratory crawler").
#include <QJsonObject>
#include <QString>

#include "robotlink/servo_status.h"

namespace crawlerlab::cli {

QJsonObject servosJson(const robot::ServoStatus& status);
QString servosText(const robot::ServoStatus& status);
/** One line for a fault report the robot sent on its own ("servo fault: hand (ID 2): overload"). */
QString servoFaultLine(const robot::ServoStatus& report);

}  // namespace crawlerlab::cli

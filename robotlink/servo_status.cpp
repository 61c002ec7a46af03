// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robotlink/servo_status.h"

#include "core/dynamixel/ax12_control_table.h"
#include "core/dynamixel/dynamixel_packet.h"

namespace crawlerlab::robot {

ServoStatus servoStatusFrom(const proto::ServoStatusInfo& info) {
    ServoStatus s;
    s.faults = info.faults;
    s.timeouts = info.timeouts;
    s.retries = info.retries;
    s.lastFault = info.lastFault;
    s.lastFaultServo = info.lastFaultServo;
    s.lastFaultError = info.lastFaultError;
    for (uint8_t i = 0; i < info.count && info.readings; ++i) s.servos.push_back(proto::servoReading(info, i));
    return s;
}

double servoDegrees(uint16_t position) {
    return position * static_cast<double>(core::ax12::kPositionRangeDegrees) / (core::ax12::kPositionMax + 1);
}

double servoLoadPercent(int16_t load) {
    return load / 10.23;
}

std::string robotKindName(uint8_t kind) {
    switch (static_cast<proto::RobotKind>(kind)) {
    case proto::RobotKind::Prototype: return "prototype";
    case proto::RobotKind::Lab: return "lab";
    }
    return std::to_string(kind) + " (unknown)";
}

bool isKnownRobotKind(uint8_t kind) {
    return kind == static_cast<uint8_t>(proto::RobotKind::Prototype) ||
           kind == static_cast<uint8_t>(proto::RobotKind::Lab);
}

std::string servoFaultName(uint8_t kind) {
    switch (static_cast<proto::ServoFaultKind>(kind)) {
    case proto::ServoFaultKind::None: return "none";
    case proto::ServoFaultKind::NoAnswer: return "no answer";
    case proto::ServoFaultKind::Overload: return "overload";
    case proto::ServoFaultKind::Stalled: return "stalled";
    case proto::ServoFaultKind::ServoError: return "servo error";
    }
    return "fault " + std::to_string(kind);
}

std::string servoErrorNames(uint8_t error) {
    std::string names;
    for (uint8_t bit = 1; bit != 0x80; bit = static_cast<uint8_t>(bit << 1)) {
        if (!(error & bit)) continue;
        if (!names.empty()) names += ", ";
        names += core::dynamixel::statusErrorName(bit);
    }
    return names;
}

std::string servoName(uint8_t id) {
    return id == 1 ? "arm" : id == 2 ? "hand" : "servo " + std::to_string(id);
}

uint8_t servoErrorsBesideFault(uint8_t kind, uint8_t error) {
    // An overload fault is the servo's overload bit: it is not named twice.
    if (kind == static_cast<uint8_t>(proto::ServoFaultKind::Overload))
        error &= static_cast<uint8_t>(~core::dynamixel::ErrorOverload);
    return error;
}

std::string describeServoFault(uint8_t kind, uint8_t servo, uint8_t error) {
    std::string text = servoName(servo) + " (ID " + std::to_string(servo) + "): " + servoFaultName(kind);
    const std::string bits = servoErrorNames(servoErrorsBesideFault(kind, error));
    if (!bits.empty()) text += " (" + bits + ")";
    return text;
}

}  // namespace crawlerlab::robot

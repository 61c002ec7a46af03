// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The lab robot's servo status as the host keeps it (docs/protocol.md,
// "Servo status"), and the names the CLI and its JSON use for robot kinds,
// fault kinds and the AX-12's error bits.
#include <cstdint>
#include <string>
#include <vector>

#include "core/protocol/messages.h"

namespace crawlerlab::robot {

namespace proto = core::protocol;

struct ServoStatus {
    uint16_t faults = 0;    ///< moves that ended in a fault since the robot's power-on
    uint16_t timeouts = 0;  ///< servo answers that did not come
    uint16_t retries = 0;
    uint8_t lastFault = 0;  ///< proto::ServoFaultKind
    uint8_t lastFaultServo = 0;
    uint8_t lastFaultError = 0;
    std::vector<proto::ServoReading> servos;
};

/** Copies a parsed GetServoStatus (its readings still in the frame's buffer) into a ServoStatus. */
ServoStatus servoStatusFrom(const proto::ServoStatusInfo& info);

/** An AX-12 position (0..1023 over 0..300 degrees) in degrees. */
double servoDegrees(uint16_t position);
/** A Present Load (-1023..1023, counter-clockwise positive) in percent of the maximum torque. */
double servoLoadPercent(int16_t load);

/** "prototype", "lab", or "N (unknown)" for a kind this host does not know. */
std::string robotKindName(uint8_t kind);
/** Whether robotKindName() has a name for `kind`. */
bool isKnownRobotKind(uint8_t kind);
/** "none", "no answer", "overload", "stalled", "servo error". */
std::string servoFaultName(uint8_t kind);
/** The error bits' names joined by ", " ("overload, overheating"); "" for none. */
std::string servoErrorNames(uint8_t error);
/** The error bits a fault's description names besides the fault (an overload fault's overload bit is the fault). */
uint8_t servoErrorsBesideFault(uint8_t kind, uint8_t error);
/**
 * "hand (ID 2): overload", the fault of a NAK ServoFault's detail or a status's last fault, with the error bits
 * servoErrorsBesideFault() leaves: "hand (ID 2): overload (overheating)".
 */
std::string describeServoFault(uint8_t kind, uint8_t servo, uint8_t error = 0);
/** "arm" for ID 1, "hand" for ID 2 (the lab crawler's wiring), else "servo N". */
std::string servoName(uint8_t id);

}  // namespace crawlerlab::robot

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The AX-12's control table (ROBOTIS e-Manual, "AX-12+, AX-12A", "Control
// Table of EEPROM Area" and "of RAM Area"): addresses, factory values, units.
// 16-bit entries are little-endian (low byte at the address).
#include <stdint.h>

namespace crawlerlab {
namespace core {
namespace ax12 {

enum Address : uint8_t {
    // EEPROM area
    ModelNumber = 0,
    FirmwareVersion = 2,
    Id = 3,
    BaudRate = 4,
    ReturnDelayTime = 5,  ///< units of 2 us, factory 250 (500 us)
    CwAngleLimit = 6,
    CcwAngleLimit = 8,
    TemperatureLimit = 11,   ///< degrees Celsius, factory 70
    MinVoltageLimit = 12,    ///< 0.1 V, factory 60
    MaxVoltageLimit = 13,    ///< 0.1 V, factory 140
    MaxTorque = 14,          ///< 0.1 %, factory 1023; Torque Limit takes this value at power-on
    StatusReturnLevel = 16,  ///< 0: PING only, 1: PING and READ, 2: every instruction (factory)
    AlarmLed = 17,
    Shutdown = 18,  ///< error bits that zero Torque Limit; factory 36 (overheating, overload)
    // RAM area
    TorqueEnable = 24,
    Led = 25,
    CwComplianceMargin = 26,
    CcwComplianceMargin = 27,
    CwComplianceSlope = 28,
    CcwComplianceSlope = 29,
    GoalPosition = 30,  ///< 0..1023 over 0..300 degrees
    MovingSpeed = 32,   ///< 0: as fast as it can; else about 0.111 rpm per unit
    TorqueLimit = 34,   ///< 0.1 %; 0 after an alarm shutdown until written again
    PresentPosition = 36,
    PresentSpeed = 38,    ///< bit 10: clockwise
    PresentLoad = 40,     ///< 0.1 % of the maximum torque; bit 10: clockwise
    PresentVoltage = 42,  ///< 0.1 V
    PresentTemperature = 43,
    Registered = 44,
    Moving = 46,
    Lock = 47,
    Punch = 48,
};

/** Bytes of the control table (the last entry, Punch, ends at 49). */
const uint8_t kControlTableSize = 50;
const uint16_t kModelNumber = 12;
/** Position units: 1024 over 300 degrees, about 0.29 degrees each. */
const uint16_t kPositionMax = 1023;
const uint16_t kPositionRangeDegrees = 300;
/** Bit 10 of Present Speed and Present Load: the direction (1 = clockwise). */
const uint16_t kDirectionBit = 0x400;

/** Present Load as a signed fraction of the maximum torque in 0.1 % (-1023..1023, clockwise negative). */
inline int16_t signedLoad(uint16_t raw) {
    const int16_t magnitude = static_cast<int16_t>(raw & 0x3FF);
    return (raw & kDirectionBit) ? static_cast<int16_t>(-magnitude) : magnitude;
}

}  // namespace ax12
}  // namespace core
}  // namespace crawlerlab

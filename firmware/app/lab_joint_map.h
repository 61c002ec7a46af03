// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Where the lab crawler's AX-12s stand for each grid cell (docs/hardware.md,
// "Servo mapping"). An AX-12 position is 0..1023 over 0..300 degrees, 512 the
// centre. The arm (ID 1) spans 60 degrees about the centre, the hand (ID 2)
// 150 degrees: the joint ranges of the CS188 crawler the simulator plays
// (arm -30..30 degrees, hand -150..0), split evenly over the grid's rows and
// columns as the prototype's pulse widths are.
#include "firmware/app/config.h"

namespace crawlerlab {
namespace firmware {

const uint8_t kArmServoId = 1;
const uint8_t kHandServoId = 2;

// 60 degrees = 204.6 position units; 150 degrees = 511.5.
const uint16_t kArmPositionMin = 410, kArmPositionMax = 614;
const uint16_t kHandPositionMin = 256, kHandPositionMax = 768;

inline uint16_t labGoal(uint8_t index, uint8_t buckets, uint16_t low, uint16_t high) {
    return static_cast<uint16_t>(low + (static_cast<uint32_t>(high - low) * index) / (buckets - 1));
}
inline uint16_t armGoal(uint16_t cell) {
    return labGoal(static_cast<uint8_t>(cell / kCols), kRows, kArmPositionMin, kArmPositionMax);
}
inline uint16_t handGoal(uint16_t cell) {
    return labGoal(static_cast<uint8_t>(cell % kCols), kCols, kHandPositionMin, kHandPositionMax);
}

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/pwm_joints.h"

#include "firmware/app/config.h"
#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace {

uint16_t pulseFor(uint8_t index, uint8_t buckets) {
    // Bucket 0 at 1.0 ms, the last at 2.0 ms: the servo's full travel split evenly.
    const uint16_t span = HAL_SERVO_MAX_US - HAL_SERVO_MIN_US;
    return static_cast<uint16_t>(HAL_SERVO_MIN_US + (static_cast<uint32_t>(span) * index) / (buckets - 1));
}

}  // namespace

uint16_t PwmJoints::armPulse(uint16_t cell) {
    return pulseFor(static_cast<uint8_t>(cell / kCols), kRows);
}
uint16_t PwmJoints::handPulse(uint16_t cell) {
    return pulseFor(static_cast<uint8_t>(cell % kCols), kCols);
}

void PwmJoints::set(uint16_t cell) {
    hal_servo_set(HAL_SERVO_ARM, armPulse(cell));
    hal_servo_set(HAL_SERVO_HAND, handPulse(cell));
}

void PwmJoints::begin(uint16_t cell, uint32_t now) {
    startMs_ = now;
    set(cell);
}

void PwmJoints::start(uint16_t cell, uint32_t now) {
    startMs_ = now;
    set(cell);
}

MoveProgress PwmJoints::poll(uint32_t now) {
    if (now - startMs_ < kMoveMs) return MoveProgress::Moving;
    settled_ = true;
    return MoveProgress::Done;
}

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The prototype's joints: two hobby servos on Timer1's PWM outputs. A servo
// says nothing back, so a move is given the time a servo needs (kMoveMs).
// poll() says Done from then on until the next start: the robot only asks while a move is under way (every
// byte of SRAM counts on the 10x10 prototype).
#include "firmware/app/move_progress.h"

namespace crawlerlab {
namespace firmware {

class PwmJoints {
public:
    PwmJoints() : startMs_(0), settled_(false) {}

    void begin(uint16_t cell, uint32_t now);
    void start(uint16_t cell, uint32_t now);
    MoveProgress poll(uint32_t now);
    bool ready() const { return true; }
    /** After power-up, once the servos can have reached the start cell: a first learned move from anywhere else
     *  would pay a wrong reward (and a host has the time to set a seed before the first action). */
    bool settled() const { return settled_; }

    /** The servo pulse widths of a grid cell (docs/hardware.md, "Servo mapping"). */
    static uint16_t armPulse(uint16_t cell);
    static uint16_t handPulse(uint16_t cell);

private:
    static void set(uint16_t cell);
    uint32_t startMs_;
    bool settled_;
};

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's joints, chosen with the board at build time: the prototype's
// hobby servos move on a PWM pulse and are given a fixed time (PwmJoints), the
// lab board's AX-12s are commanded over the servo bus and followed until they
// report they have arrived (ServoJoints). Both have the same small interface:
//   begin(cell, now)  the joints to the start cell at power-up (not a learned move)
//   start(cell, now)  one move
//   poll(now)         Done once when a move has ended, Fault once when one failed
//   ready()           a move may start
#include "firmware/app/config.h"
#include "firmware/app/move_progress.h"

#if CRAWLER_LAB_BOARD
#include "firmware/app/servo_joints.h"
namespace crawlerlab {
namespace firmware {
using Joints = ServoJoints;
}  // namespace firmware
}  // namespace crawlerlab
#else
#include "firmware/app/pwm_joints.h"
namespace crawlerlab {
namespace firmware {
using Joints = PwmJoints;
}  // namespace firmware
}  // namespace crawlerlab
#endif

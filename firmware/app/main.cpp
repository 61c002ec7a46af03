// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The firmware's entry point on the ATmega32: the paper's main loop, asleep
// between interrupts when there is nothing to do (the millisecond tick wakes
// it at least every 1 ms, a received byte at once).
#include "firmware/app/robot.h"
#include "firmware/hal/hal.h"

namespace {
crawlerlab::firmware::Robot robot;  // static: its tables show in avr-size's .bss, not on the stack
}

/** The robot's tables for the virtual crawler's report (firmware/app/robot.h, RobotProbe); C linkage: it finds
 *  the symbol by name. */
extern "C" {
extern const crawlerlab::firmware::RobotProbe crawler_probe;
__attribute__((used)) const crawlerlab::firmware::RobotProbe crawler_probe = robot.probe();
}

int main() {
    hal_init();
    robot.begin();
    for (;;) {
        if (!robot.poll()) hal_idle();
    }
}

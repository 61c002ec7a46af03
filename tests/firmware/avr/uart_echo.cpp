// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// A test image on the robot's own HAL (either board's): every byte the UART
// receives goes back complemented, so that the host can tell an echo from a
// byte of its own and check both directions at once (hal_sim_test.cpp floods
// it at the line rate). Between bytes it sleeps as the robot's main loop does.
#include "firmware/hal/hal.h"

int main() {
    hal_init();
    for (;;) {
        uint8_t byte;
        if (!hal_uart_read(&byte)) {
            hal_idle();  // the next byte's interrupt (or the millisecond tick) wakes it
            continue;
        }
        const uint8_t reply = static_cast<uint8_t>(~byte);
        while (!hal_uart_write(reply)) {
        }
    }
}

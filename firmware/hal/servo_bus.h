// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The laboratory board's half of the seam: the Dynamixel servo bus, one
// half-duplex TTL line at 1 Mbps through a tri-state buffer whose direction
// pin the HAL drives (docs/hardware.md, "The laboratory crawler"). The HAL
// turns the buffer to transmit for a packet and back to receive once its last
// stop bit has left the shift register, so that the servo's answer, which
// follows after its Return Delay Time, reaches the receiver.
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Bytes of the largest packet hal_bus_send() takes. */
enum { HAL_BUS_MAX_PACKET = 32 };

/** Starts sending a packet; false (nothing sent) while the previous one is still going out, or when too long. */
bool hal_bus_send(const uint8_t* data, uint8_t length);

/** True from hal_bus_send() until the last byte has been sent and the line is released to the servos. */
bool hal_bus_sending(void);

/** Takes one byte the servos sent; false when there is none. */
bool hal_bus_read(uint8_t* byte);

/** Drops the received bytes not read yet (before a new exchange: a late answer must not be taken for its). */
void hal_bus_discard_input(void);

#ifdef __cplusplus
}
#endif

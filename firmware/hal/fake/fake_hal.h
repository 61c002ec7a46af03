// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The host side of the seam: time, encoder pulses, switches and UART bytes
// are variables the tests set, as in QMK's test timer (advance_time(ms)).
// One fake robot per process, like the one ATmega32 it stands for.
#include <stddef.h>

#include "firmware/hal/hal.h"
#include "firmware/hal/servo_bus.h"

namespace crawlerlab {
namespace firmware {
namespace fake {

/** Everything back to power-on, the EEPROM included unless `keepEeprom` (a reset, not a new chip). */
void reset(bool keepEeprom = false);

void advanceMs(uint32_t ms);
void addEncoderTicks(int32_t ticks);
void setDipSwitches(uint8_t bits);

/** Bytes the firmware will read, in order. */
void feedUart(const uint8_t* data, size_t length);
/** Takes everything the firmware has written since the last call. */
size_t takeUart(uint8_t* out, size_t capacity);
size_t pendingUartOutput();

uint16_t servoPulse(uint8_t servo);

/** The lab board's servo bus: bytes the firmware sent since the last call (a packet leaves at once). */
size_t takeBus(uint8_t* out, size_t capacity);
/** Bytes the servos answered, for the firmware to read. */
void feedBus(const uint8_t* data, size_t length);
uint8_t* eeprom();
/** How often hal_mark(true) was called (sweeps measured). */
uint32_t markCount();

}  // namespace fake
}  // namespace firmware
}  // namespace crawlerlab

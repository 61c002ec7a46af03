// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The part of the HAL that is the same on the prototype's ATmega32 and the lab board's ATmega644P, linked into
// both images: the EEPROM through avr-libc, the measurement pin PB0 (docs/hardware.md) and sleep. The two chips'
// own files (hal_avr.cpp, avr_lab/hal_avr_lab.cpp) configure PB0 as an output and select the idle sleep mode.
#include <avr/eeprom.h>
#include <avr/io.h>
#include <avr/sleep.h>

#include "firmware/hal/hal.h"

extern "C" {

void hal_eeprom_read(uint16_t address, void* data, uint16_t length) {
    eeprom_read_block(data, reinterpret_cast<const void*>(address), length);
}

void hal_eeprom_write(uint16_t address, const void* data, uint16_t length) {
    eeprom_update_block(data, reinterpret_cast<void*>(address), length);
}

void hal_mark(bool active) {
    if (active)
        PORTB |= (1 << PB0);
    else
        PORTB &= ~(1 << PB0);
}

void hal_idle(void) {
    sleep_mode();
}

}  // extern "C"

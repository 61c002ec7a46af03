// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// A test image for core's Q1.15 multiply: it takes operands from the UART
// (v as 4 bytes, q as 2, little-endian) and answers with mulQ15(v, q), the
// AVR's hand-scheduled assembly, then mulQ15Portable(v, q) as avr-gcc
// compiles it (4 bytes each, little-endian). hal_sim_test.cpp compares both
// with an exact 64-bit reference, bit for bit.
#include "core/compact_learning.h"
#include "firmware/hal/hal.h"

namespace {

uint8_t readByte() {
    uint8_t byte;
    while (!hal_uart_read(&byte)) hal_idle();
    return byte;
}

void writeWord(uint32_t word) {
    for (uint8_t i = 0; i < 4; ++i) {
        while (!hal_uart_write(static_cast<uint8_t>(word >> (8 * i)))) {
        }
    }
}

}  // namespace

int main() {
    hal_init();
    for (;;) {
        uint32_t v = 0;
        for (uint8_t i = 0; i < 4; ++i) v |= static_cast<uint32_t>(readByte()) << (8 * i);
        uint16_t q = readByte();
        q = static_cast<uint16_t>(q | (readByte() << 8));
        const int32_t value = static_cast<int32_t>(v);
        writeWord(static_cast<uint32_t>(crawlerlab::core::mulQ15(value, q)));
        writeWord(static_cast<uint32_t>(crawlerlab::core::mulQ15Portable(value, q)));
    }
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/wire.h"

namespace crawlerlab {
namespace core {
namespace protocol {

uint32_t crc32Update(uint32_t reg, uint8_t byte) {
    // Bitwise and table-free, like crc16Update(): a 1 KB table would not fit the ATmega32's RAM (avr-gcc puts
    // const arrays there), and eight shifts per byte cost about 300 cycles of the 8 300 a byte takes at
    // 19200 baud. The mask is all ones when the bit shifted out is set, which avoids a branch per bit.
    reg ^= byte;
    for (int bit = 0; bit < 8; ++bit) reg = (reg >> 1) ^ (0xEDB88320u & (0u - (reg & 1u)));
    return reg;
}

uint32_t crc32(const uint8_t* data, size_t length, uint32_t crc) {
    uint32_t reg = crc ^ kCrc32Init;
    for (size_t i = 0; i < length; ++i) reg = crc32Update(reg, data[i]);
    return reg ^ kCrc32Init;
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

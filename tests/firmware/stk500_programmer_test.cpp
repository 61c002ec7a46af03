// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The STK500v1 programmer byte for byte, against the frames of Atmel's AVR061 (command, parameters, 0x20;
// answers 0x14 ... 0x10) and the ATmega32 datasheet's serial-programming instructions.
#include "firmware/sim/stk500_programmer.h"

#include <gtest/gtest.h>

namespace crawlerlab::firmware {
namespace {

using Bytes = std::vector<uint8_t>;

ProgrammableChip atmega32() {
    ProgrammableChip chip;
    chip.flash.assign(32768, 0xFF);
    chip.eeprom.assign(1024, 0xFF);
    chip.signature[0] = 0x1E, chip.signature[1] = 0x95, chip.signature[2] = 0x02;
    chip.lowFuse = 0xE1, chip.highFuse = 0x99;  // the ATmega32's factory fuses
    return chip;
}

Bytes send(Stk500Programmer& p, const Bytes& in) {
    return p.receive(in.data(), in.size());
}

TEST(Stk500Programmer, AnswersSyncParametersAndSignature) {
    ProgrammableChip chip = atmega32();
    Stk500Programmer p(chip);
    EXPECT_EQ(send(p, {0x30, 0x20}), (Bytes{0x14, 0x10}));
    EXPECT_EQ(send(p, {0x41, 0x81, 0x20}), (Bytes{0x14, 1, 0x10}));  // SW major
    EXPECT_EQ(send(p, {0x41, 0x77, 0x20}), (Bytes{0x14, 0, 0x11}));  // unknown parameter: FAILED
    EXPECT_EQ(send(p, {0x75, 0x20}), (Bytes{0x14, 0x1E, 0x95, 0x02, 0x10}));
    // A frame cut into pieces is answered when it is complete; two frames at once get two answers.
    EXPECT_TRUE(send(p, {0x41}).empty());
    EXPECT_EQ(send(p, {0x82, 0x20, 0x30, 0x20}), (Bytes{0x14, 18, 0x10, 0x14, 0x10}));
    // SET_DEVICE (20 parameters) and SET_DEVICE_EXT (a count of 5 and 4 parameters), as avrdude sends them.
    Bytes device(22, 0);
    device[0] = 0x42, device[21] = 0x20;
    EXPECT_EQ(send(p, device), (Bytes{0x14, 0x10}));
    EXPECT_EQ(send(p, {0x45, 5, 4, 0xD7, 0xA0, 1, 0x20}), (Bytes{0x14, 0x10}));
    // No EOP where one belongs: NOSYNC for each byte dropped, until a GET_SYNC is in step again.
    EXPECT_EQ(send(p, {0x30, 0x00}), (Bytes{0x15}));
    EXPECT_EQ(send(p, {0x30, 0x20}), (Bytes{0x15, 0x14, 0x10}));
}

TEST(Stk500Programmer, WritesAndReadsPagesAndFusesAndReleasesTheMcu) {
    ProgrammableChip chip = atmega32();
    Stk500Programmer p(chip);
    EXPECT_EQ(send(p, {0x50, 0x20}), (Bytes{0x14, 0x10}));
    EXPECT_TRUE(p.programming());
    // Chip erase through UNIVERSAL (AC 80 00 00), then a page of 4 bytes at word address 0x40 (byte 0x80).
    chip.flash[5] = 0x00;
    EXPECT_EQ(send(p, {0x56, 0xAC, 0x80, 0x00, 0x00, 0x20}), (Bytes{0x14, 0x00, 0x10}));
    EXPECT_EQ(chip.flash[5], 0xFF);
    EXPECT_EQ(send(p, {0x55, 0x40, 0x00, 0x20}), (Bytes{0x14, 0x10}));
    EXPECT_EQ(send(p, {0x64, 0x00, 0x04, 'F', 0x0C, 0x94, 0x2A, 0x00, 0x20}), (Bytes{0x14, 0x10}));
    EXPECT_EQ(chip.flash[0x80], 0x0C);
    EXPECT_EQ(chip.flash[0x83], 0x00);
    EXPECT_EQ(send(p, {0x74, 0x00, 0x05, 'F', 0x20}), (Bytes{0x14, 0x0C, 0x94, 0x2A, 0x00, 0xFF, 0x10}));
    // The fuses: write low (AC A0), high (AC A8), read them back (50 00, 58 08).
    EXPECT_EQ(send(p, {0x56, 0xAC, 0xA0, 0x00, 0xFF, 0x20}), (Bytes{0x14, 0xFF, 0x10}));
    EXPECT_EQ(send(p, {0x56, 0xAC, 0xA8, 0x00, 0xC9, 0x20}), (Bytes{0x14, 0xC9, 0x10}));
    EXPECT_EQ(send(p, {0x56, 0x50, 0x00, 0x00, 0x00, 0x20}), (Bytes{0x14, 0xFF, 0x10}));
    EXPECT_EQ(send(p, {0x56, 0x58, 0x08, 0x00, 0x00, 0x20}), (Bytes{0x14, 0xC9, 0x10}));
    EXPECT_FALSE(p.takeRelease());
    EXPECT_EQ(send(p, {0x51, 0x20}), (Bytes{0x14, 0x10}));
    EXPECT_FALSE(p.programming());
    EXPECT_TRUE(p.takeRelease());
    EXPECT_FALSE(p.takeRelease());
    EXPECT_EQ(p.sessionSummary(), "wrote 4 bytes of flash and 0 of EEPROM; fuses low 0xff high 0xc9 extended 0xff");
}

TEST(Stk500Programmer, ProgrammingOnlyClearsBitsAndAWornCellReadsZero) {
    ProgrammableChip chip = atmega32();
    chip.wornFlashByte = 1;
    Stk500Programmer p(chip);
    // Outside programming mode a page is refused.
    EXPECT_EQ(send(p, {0x64, 0x00, 0x02, 'F', 0x12, 0x34, 0x20}), (Bytes{0x14, 0x11}));
    send(p, {0x50, 0x20});
    send(p, {0x55, 0x00, 0x00, 0x20});
    send(p, {0x64, 0x00, 0x02, 'F', 0xF0, 0x34, 0x20});
    send(p, {0x64, 0x00, 0x02, 'F', 0x0F, 0xFF, 0x20});  // without an erase: only the cleared bits stay
    EXPECT_EQ(send(p, {0x74, 0x00, 0x02, 'F', 0x20}), (Bytes{0x14, 0x00, 0x00, 0x10}));
}

}  // namespace
}  // namespace crawlerlab::firmware

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Dynamixel Protocol 1.0 packets against the examples of the ROBOTIS
// e-Manual's Protocol 1.0 page (https://emanual.robotis.com/docs/en/dxl/protocol1/,
// sections "Instruction Checksum", "Error", "Instruction Details": Ping, Read,
// Write, Reg Write, Action, Factory Reset, Sync Write, Bulk Read), byte for byte:
// the builders write the manual's instruction packets and the parser reads its
// status packets.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/dynamixel/dynamixel_parser.h"

using namespace crawlerlab::core::dynamixel;

namespace {

using Bytes = std::vector<uint8_t>;

template <typename Build>
Bytes built(Build build) {
    uint8_t out[64];
    const size_t n = build(out, sizeof out);
    return Bytes(out, out + n);
}

/** Every packet the parser finds in `bytes`, as "id code params...". */
std::vector<std::string> parsed(const Bytes& bytes, ParserCounters* counters = nullptr) {
    uint8_t window[parserWindowFor(kMaxParameters)];
    PacketParser parser(window, sizeof window);
    std::vector<std::string> out;
    for (uint8_t b : bytes) {
        parser.push(b);
        Packet p;
        ParseEvent e;
        while ((e = parser.take(p)) != ParseEvent::None) {
            if (e != ParseEvent::Packet) continue;
            std::string s = std::to_string(p.id) + " " + std::to_string(p.code);
            for (uint8_t i = 0; i < p.count; ++i) s += " " + std::to_string(p.parameters[i]);
            out.push_back(s);
        }
    }
    if (counters) *counters = parser.counters();
    return out;
}

}  // namespace

TEST(DynamixelPacket, TheChecksumIsTheManualsWorkedExample) {
    // ID 1, LENGTH 5, INSTRUCTION 3, parameters 0x0C 0x64 0xAA: ~0x123, low byte, is 0xDC.
    const uint8_t parameters[] = {0x0C, 0x64, 0xAA};
    EXPECT_EQ(checksum(0x01, 0x05, 0x03, parameters, 3), 0xDC);
    EXPECT_EQ(built([&](uint8_t* o, size_t c) { return writePacket(o, c, 1, 3, parameters, 3); }),
              (Bytes{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC}));
}

TEST(DynamixelPacket, EachInstructionIsWrittenAsInTheManualsExamples) {
    EXPECT_EQ(built([](uint8_t* o, size_t c) { return writePing(o, c, 1); }),
              (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
    // Read Present Temperature (43 = 0x2B), one byte, of ID 1.
    EXPECT_EQ(built([](uint8_t* o, size_t c) { return writeRead(o, c, 1, 0x2B, 1); }),
              (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}));
    // Write ID (3) = 1 to the broadcast ID.
    const uint8_t one = 1;
    EXPECT_EQ(built([&](uint8_t* o, size_t c) { return writeWrite(o, c, kBroadcastId, 3, &one, 1); }),
              (Bytes{0xFF, 0xFF, 0xFE, 0x04, 0x03, 0x03, 0x01, 0xF6}));
    // Reg Write Goal Position (30) = 500 to ID 1, then Action to everyone.
    const uint8_t goal[] = {0xF4, 0x01};
    EXPECT_EQ(built([&](uint8_t* o, size_t c) { return writeWrite(o, c, 1, 0x1E, goal, 2, true); }),
              (Bytes{0xFF, 0xFF, 0x01, 0x05, 0x04, 0x1E, 0xF4, 0x01, 0xE2}));
    EXPECT_EQ(built([](uint8_t* o, size_t c) { return writeAction(o, c); }),
              (Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}));
    // Factory Reset of ID 0.
    EXPECT_EQ(built([](uint8_t* o, size_t c) {
                  return writePacket(o, c, 0, static_cast<uint8_t>(Instruction::FactoryReset), nullptr, 0);
              }),
              (Bytes{0xFF, 0xFF, 0x00, 0x02, 0x06, 0xF7}));
}

TEST(DynamixelPacket, SyncWriteOfGoalAndSpeedToTwoServosIsTheManualsPacket) {
    // ID 0: goal 0x010, speed 0x150; ID 1: goal 0x220, speed 0x360 (4 bytes from Goal Position, 30).
    const uint8_t ids[] = {0, 1};
    const uint8_t data[] = {0x10, 0x00, 0x50, 0x01, 0x20, 0x02, 0x60, 0x03};
    EXPECT_EQ(built([&](uint8_t* o, size_t c) { return writeSyncWrite(o, c, 0x1E, 4, ids, data, 2); }),
              (Bytes{0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20, 0x02, 0x60,
                     0x03, 0x67}));
}

TEST(DynamixelPacket, TheManualsStatusPacketsAreRead) {
    EXPECT_EQ(parsed({0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}), (std::vector<std::string>{"1 0"}));  // Ping's
    EXPECT_EQ(parsed({0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB}),
              (std::vector<std::string>{"1 0 32"}));  // Read: 32 degrees Celsius
    EXPECT_EQ(parsed({0xFF, 0xFF, 0x00, 0x02, 0x00, 0xFD}), (std::vector<std::string>{"0 0"}));  // Factory Reset's
    // Bulk Read's two answers, back to back (the manual's example bytes, two parameters each).
    EXPECT_EQ(parsed({0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x80, 0x7A, 0xFF, 0xFF, 0x02, 0x04, 0x00, 0x00, 0x80, 0x79}),
              (std::vector<std::string>{"1 0 0 128", "2 0 0 128"}));
}

TEST(DynamixelPacket, TheManualsErrorByteDecodesToOverloadAndOverheating) {
    // "0xFF 0xFF 0x01 0x02 0x24 0xD8 ... Bit5 and Bit2 become 1 ... Overload and Overheating Errors".
    EXPECT_EQ(parsed({0xFF, 0xFF, 0x01, 0x02, 0x24, 0xD8}), (std::vector<std::string>{"1 36"}));
    std::vector<std::string> names;
    for (uint8_t bit = 1; bit != 0; bit = static_cast<uint8_t>(bit << 1))
        if ((0x24 & bit) && statusErrorName(bit)) names.push_back(statusErrorName(bit));
    EXPECT_EQ(names, (std::vector<std::string>{"overheating", "overload"}));
}

TEST(DynamixelPacket, EveryErrorBitHasItsNameAndBitSevenNone) {
    const std::vector<std::string> expected = {"input voltage", "angle limit", "overheating", "range",
                                               "checksum",      "overload",    "instruction"};
    for (int bit = 0; bit < 7; ++bit) {
        const char* name = statusErrorName(static_cast<uint8_t>(1 << bit));
        ASSERT_NE(name, nullptr) << bit;
        EXPECT_EQ(name, expected[bit]);
    }
    EXPECT_EQ(statusErrorName(0x80), nullptr);
    EXPECT_EQ(statusErrorName(0x03), nullptr);  // two bits are not one error
    EXPECT_EQ(statusErrorName(0), nullptr);
    EXPECT_EQ(kStatusErrorBits, ErrorInputVoltage | ErrorAngleLimit | ErrorOverheating | ErrorRange | ErrorChecksum |
                                    ErrorOverload | ErrorInstruction);
}

TEST(DynamixelPacket, BuildersRefuseWhatDoesNotFit) {
    uint8_t out[8];
    EXPECT_EQ(writeRead(out, 7, 1, 0, 1), 0u);  // a READ is 8 bytes
    EXPECT_EQ(writeRead(out, 8, 1, 0, 1), 8u);
    uint8_t big[300];
    const uint8_t data[kMaxParameters] = {};
    EXPECT_EQ(writePacket(big, sizeof big, 1, 3, data, kMaxParameters), size_t{kMaxParameters} + kPacketOverhead);
    EXPECT_EQ(writeWrite(big, sizeof big, 1, 0, data, kMaxParameters), 0u);  // the address makes 254 parameters
    const uint8_t ids[2] = {1, 2};
    EXPECT_EQ(writeSyncWrite(big, sizeof big, 30, 0, ids, data, 2), 0u);  // no data per servo
    EXPECT_EQ(writeSyncWrite(big, sizeof big, 30, 2, ids, data, 0), 0u);  // no servo
}

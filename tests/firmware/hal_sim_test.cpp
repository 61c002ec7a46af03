// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The AVR HALs' own test images (tests/firmware/avr) in simavr, on both
// boards: the UART rings flooded in both directions at the line rate for a
// simulated minute without a byte lost, duplicated or reordered, and core's
// assembly Q1.15 multiply against the portable one and an exact 64-bit
// reference, bit for bit, on edge and random operands.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "firmware/sim/virtual_crawler.h"

using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
using crawlerlab::firmware::VirtualRobot;

namespace {

struct Board {
    const char* name;
    VirtualRobot robot;
    const char* images;     ///< the board's test images without their suffix
    double bytesPerSecond;  ///< the slower of the line and simavr's UART model
};

// The host's line is 19200 baud 8N1: 1920 bytes a second. simavr 1.6 times a UART byte as a start bit, the data
// bits, a parity bit whether or not parity is on, and the stop bits, at the rate UBRR gives (51: 19231 baud), from
// the character size it sees when UBRRL is written. The 644P's UCSZ0 reads 8 data bits: 11 bits, 1748 bytes a
// second, which is what its USART0 carries in the simulator. The ATmega32's UCSRC shares its address with UBRRH,
// which the HAL writes 0 just before: 5 data bits, 8 bits, 2404 bytes a second, faster than the line.
const Board kBoards[] = {{"prototype", VirtualRobot::Prototype, CRAWLERLAB_HAL_CHECKS_PROTOTYPE, 1920},
                         {"lab", VirtualRobot::Lab, CRAWLERLAB_HAL_CHECKS_LAB, 16e6 / (16 * 52) / 11}};

void startImage(VirtualCrawler& crawler, const Board& board, const char* suffix) {
    VirtualCrawlerOptions o;
    o.robot = board.robot;
    o.elf = std::string(board.images) + suffix;
    std::string error;
    ASSERT_TRUE(crawler.start(o, error)) << error;
}

void PrintTo(const Board& board, std::ostream* out) {
    *out << board.name;
}

double wallSeconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

class HalSim : public testing::TestWithParam<Board> {};

// The host sends the counting pattern 0, 1, 2, ... without a gap; the echo image returns each byte complemented
// as soon as it has taken it from the receive ring, so the echo runs at the line rate too. Any byte lost in the
// receive ring (an overrun) or the transmit ring, stored late or read early (the ordering the rings must keep),
// shows as a wrong byte at its place in the echo; a run of 256 lost bytes, invisible in the pattern, in the count.
TEST_P(HalSim, UartRingsCarryAFullRateFloodBothWaysForASimulatedMinute) {
    const Board& board = GetParam();
    VirtualCrawler crawler;
    startImage(crawler, board, "-uart-echo.elf");
    ASSERT_TRUE(crawler.run(0.01));  // hal_init() enables the receiver: bytes before it are lost on the chip too
    const auto wallStart = std::chrono::steady_clock::now();
    const double kSeconds = 60, kStep = 0.05;
    // Enough bytes ahead that the bridge's queue never runs dry within a step: a step carries 96 line bytes.
    const uint64_t kAhead = 256;
    uint64_t sent = 0, echoed = 0, wrong = 0, firstWrong = UINT64_MAX;
    std::vector<uint8_t> chunk;
    auto check = [&](const std::vector<uint8_t>& got) {
        for (uint8_t byte : got) {
            const uint8_t expected = static_cast<uint8_t>(~echoed);
            if (byte != expected) {
                ++wrong;
                if (firstWrong == UINT64_MAX) firstWrong = echoed;
            }
            ++echoed;
        }
    };
    for (double t = 0; t < kSeconds; t += kStep) {
        chunk.clear();
        while (sent < echoed + kAhead) chunk.push_back(static_cast<uint8_t>(sent++));
        crawler.send(chunk);
        ASSERT_TRUE(crawler.run(kStep)) << board.name << ": the image stopped at " << crawler.seconds() << " s";
        check(crawler.receive());
    }
    // The tail: the last bytes still in the queue, the rings and the shift registers.
    ASSERT_TRUE(crawler.run(0.5));
    check(crawler.receive());
    const double wall = wallSeconds(wallStart);

    EXPECT_EQ(wrong, 0u) << board.name << ": the first wrong echo is byte " << firstWrong;
    EXPECT_EQ(echoed, sent) << board.name << ": bytes lost (or added) on the way";
    // Full rate both ways: the minute carried what the slower of the line and the simulated UART carries.
    EXPECT_GT(static_cast<double>(echoed), 0.995 * board.bytesPerSecond * kSeconds) << board.name;
    std::printf("%s: %llu bytes each way in %.0f simulated seconds (%.0f B/s of %.0f), %.1f s wall\n", board.name,
                static_cast<unsigned long long>(echoed), crawler.seconds(), echoed / kSeconds, board.bytesPerSecond,
                wall);
}

/** floor(v q / 2^15) for q below 1.0 (0x8000), v for q at or above it: the contract of mulQ15, in 64 bits. */
int32_t referenceMulQ15(int32_t v, uint16_t q) {
    if (q >= 0x8000) return v;
    const int64_t product = static_cast<int64_t>(v) * q;
    const int64_t quotient = product / 32768;  // rounds towards zero: step down for negative remainders
    return static_cast<int32_t>(quotient * 32768 > product ? quotient - 1 : quotient);
}

struct Operands {
    int32_t v;
    uint16_t q;
};

std::vector<Operands> q15Operands() {
    // The edges: the int32 extremes and their neighbours, 0 and one LSB either side, the 16-bit word boundaries
    // where the multiply splits v; q from 0 and one LSB up to the largest fraction below 1.0, 1.0 itself, and the
    // patterns above it (0xFFFF is -1 as an int16: a multiply of -1 by "-1" saturates to v, as 1.0 does).
    const int32_t vs[] = {INT32_MIN, INT32_MIN + 1, -65537, -65536, -65535, -32769, -32768,        -2,       -1, 0, 1,
                          2,         32767,         32768,  65535,  65536,  65537,  INT32_MAX - 1, INT32_MAX};
    const uint16_t qs[] = {0, 1, 2, 0x3FFF, 0x4000, 0x4001, 0x7FFE, 0x7FFF, 0x8000, 0x8001, 0xFFFF};
    std::vector<Operands> out;
    for (int32_t v : vs)
        for (uint16_t q : qs) out.push_back({v, q});
    std::mt19937 rng(19);
    std::uniform_int_distribution<uint32_t> word;
    std::uniform_int_distribution<int> fraction(0, 0x8000), small(-70000, 70000);
    for (int i = 0; i < 1500; ++i) {
        // Mostly whole-range v; a third small, where the low 16 bits decide the floor.
        const int32_t v = i % 3 == 0 ? small(rng) : static_cast<int32_t>(word(rng));
        out.push_back({v, static_cast<uint16_t>(fraction(rng))});
    }
    return out;
}

uint32_t word32(const std::vector<uint8_t>& bytes, size_t at) {
    return bytes[at] | (bytes[at + 1] << 8) | (bytes[at + 2] << 16) | (static_cast<uint32_t>(bytes[at + 3]) << 24);
}

TEST_P(HalSim, AssemblyQ15MultiplyMatchesThePortableOneBitForBit) {
    const Board& board = GetParam();
    VirtualCrawler crawler;
    startImage(crawler, board, "-q15-multiply.elf");
    ASSERT_TRUE(crawler.run(0.01));  // past hal_init()
    const auto wallStart = std::chrono::steady_clock::now();
    const std::vector<Operands> cases = q15Operands();
    // At most 8 cases on the way: 48 operand bytes fit the receive ring while the image waits for its transmit ring.
    const size_t kWindow = 8, kAnswerBytes = 8;
    std::vector<uint8_t> answers;
    size_t sent = 0;
    for (int step = 0; answers.size() < cases.size() * kAnswerBytes && step < 20000; ++step) {
        std::vector<uint8_t> bytes;
        for (; sent < cases.size() && sent < answers.size() / kAnswerBytes + kWindow; ++sent) {
            const uint32_t v = static_cast<uint32_t>(cases[sent].v);
            for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
            bytes.push_back(static_cast<uint8_t>(cases[sent].q));
            bytes.push_back(static_cast<uint8_t>(cases[sent].q >> 8));
        }
        crawler.send(bytes);
        ASSERT_TRUE(crawler.run(0.01));
        const std::vector<uint8_t> got = crawler.receive();
        answers.insert(answers.end(), got.begin(), got.end());
    }
    ASSERT_EQ(answers.size(), cases.size() * kAnswerBytes) << board.name;
    int mismatches = 0;
    for (size_t i = 0; i < cases.size() && mismatches < 10; ++i) {
        const Operands& c = cases[i];
        const int32_t expected = referenceMulQ15(c.v, c.q);
        const int32_t assembly = static_cast<int32_t>(word32(answers, i * kAnswerBytes));
        const int32_t portable = static_cast<int32_t>(word32(answers, i * kAnswerBytes + 4));
        const bool ok = assembly == expected && portable == expected;
        mismatches += ok ? 0 : 1;
        EXPECT_TRUE(ok) << board.name << ": v " << c.v << " q 0x" << std::hex << c.q << std::dec << ": expected "
                        << expected << ", assembly " << assembly << ", portable " << portable;
    }
    std::printf("%s: %zu Q1.15 products checked in %.1f simulated seconds, %.1f s wall\n", board.name, cases.size(),
                crawler.seconds(), wallSeconds(wallStart));
}

INSTANTIATE_TEST_SUITE_P(Boards, HalSim, testing::ValuesIn(kBoards),
                         [](const testing::TestParamInfo<Board>& info) { return std::string(info.param.name); });

}  // namespace

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The lab image (crawlerlab-firmware-lab) in simavr on the virtual lab
// crawler: an ATmega644P whose joints are two simulated AX-12s on USART1
// carrying the kinematic crawler's load. It answers as the lab robot, learns
// the carpet gait faster than real time, and reports a servo that stops
// answering or stalls, then recovers; the figures of docs/performance.md
// ("The laboratory crawler") are printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "firmware/sim/lab_servo_bus.h"
#include "firmware/sim/virtual_crawler.h"
#include "firmware_test_support.h"

using crawlerlab::firmware::LabServoBus;
using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
using crawlerlab::firmware::VirtualRobot;
using firmware_test::Reply;
namespace proto = crawlerlab::core::protocol;

namespace {

VirtualCrawlerOptions labOptions(bool autostart = true) {
    VirtualCrawlerOptions o;
    o.robot = VirtualRobot::Lab;
    o.elf = CRAWLERLAB_FIRMWARE_LAB_ELF;
    o.autostart = autostart;
    o.resetLearning = true;
    return o;
}

/**
 * Sends `m` and runs until its answer (same type and sequence number) has come, at most 2 s; returns every frame
 * received meanwhile (telemetry and fault reports too). Answers queue behind telemetry on the 19200-baud radio.
 */
std::vector<Reply> exchange(VirtualCrawler& crawler, firmware_test::ReplyDecoder& host, const proto::Message& m,
                            double seconds = 0.01) {
    crawler.send(firmware_test::encode(m));
    std::vector<Reply> all;
    for (double t = 0; t < 2; t += seconds) {
        EXPECT_TRUE(crawler.run(seconds));
        const std::vector<Reply> got = host.push(crawler.receive());
        all.insert(all.end(), got.begin(), got.end());
        for (const Reply& r : got)
            if (r.message.isResponse() && r.message.type == m.type && r.message.seq == m.seq) return all;
    }
    ADD_FAILURE() << "no answer to message type " << int(m.type);
    return all;
}

/** The last frame of `type` with `flags` set. */
const Reply* find(const std::vector<Reply>& replies, proto::MessageType type, uint8_t flags) {
    const Reply* last = nullptr;
    for (const Reply& r : replies)
        if (r.message.type == type && (r.message.flags & flags) == flags) last = &r;
    return last;
}

uint8_t nextSeq() {
    static uint8_t seq = 100;
    return ++seq;
}

/** The robot's step count (GetStatus). */
uint32_t steps(VirtualCrawler& crawler, firmware_test::ReplyDecoder& host) {
    const auto replies = exchange(crawler, host, proto::makeCommand(proto::MessageType::GetStatus, nextSeq()));
    const Reply* r = find(replies, proto::MessageType::GetStatus, proto::FlagResponse);
    EXPECT_NE(r, nullptr);
    return r ? r->message.status.steps : 0;
}

std::string vectorBytes(const std::string& name) {
    std::ifstream in(CRAWLERLAB_SOURCE_DIR "/tests/data/protocol/vectors.txt");
    for (std::string line; std::getline(in, line);)
        if (line.rfind(name + " |", 0) == 0) {
            const size_t a = line.find('|') + 1, b = line.find('|', a);
            std::istringstream hex(line.substr(a, b - a));
            std::string out;
            for (std::string byte; hex >> byte;) out += static_cast<char>(std::stoul(byte, nullptr, 16));
            return out;
        }
    return "";
}

TEST(VirtualLabCrawler, AnImageForTheOtherRobotIsRefusedWithItsMcu) {
    for (bool lab : {true, false}) {
        VirtualCrawler crawler;
        VirtualCrawlerOptions o = labOptions(false);
        o.robot = lab ? VirtualRobot::Lab : VirtualRobot::Prototype;
        o.elf = lab ? CRAWLERLAB_FIRMWARE_ELF : CRAWLERLAB_FIRMWARE_LAB_ELF;
        std::string error;
        EXPECT_FALSE(crawler.start(o, error));
        EXPECT_NE(error.find(lab ? "is an image for the atmega32, not for the lab robot's atmega644p"
                                 : "is an image for the atmega644p, not for the prototype's atmega32"),
                  std::string::npos)
            << error;
    }
}

TEST(VirtualLabCrawler, TheLabImageAnswersAsTheLabRobot) {
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(labOptions(false), error)) << error;
    ASSERT_TRUE(crawler.run(0.2));
    const std::string hello = vectorBytes("hello_command"), reply = vectorBytes("hello_reply_lab");
    ASSERT_FALSE(reply.empty());
    crawler.send(reinterpret_cast<const uint8_t*>(hello.data()), hello.size());
    ASSERT_TRUE(crawler.run(0.1));
    const std::vector<uint8_t> got = crawler.receive();
    EXPECT_EQ(std::string(got.begin(), got.end()), reply) << "the shared vector, byte for byte";
    firmware_test::ReplyDecoder host;
    const auto replies = exchange(crawler, host, proto::makeCommand(proto::MessageType::GetServoStatus, 3));
    const Reply* r = find(replies, proto::MessageType::GetServoStatus, proto::FlagResponse);
    ASSERT_NE(r, nullptr);
    ASSERT_FALSE(r->message.isNak());
    ASSERT_EQ(r->message.servos.count, 2);
    proto::ServoStatusInfo s = r->message.servos;
    s.readings = r->data.data();
    for (uint8_t k = 0; k < 2; ++k) {
        const proto::ServoReading reading = proto::servoReading(s, k);
        EXPECT_EQ(reading.id, k + 1);
        EXPECT_EQ(reading.flags & proto::ServoAnswering, proto::ServoAnswering);
        EXPECT_NEAR(reading.voltage, 111, 3);
        EXPECT_GE(reading.temperature, 25);
    }
    EXPECT_EQ(s.faults, 0);
}

/** Encoder ticks per 10 simulated seconds, after `learn` seconds of learning. */
std::vector<int64_t> walk(VirtualCrawler& crawler, double learn, int windows) {
    EXPECT_TRUE(crawler.run(learn));
    std::vector<int64_t> gains;
    for (int i = 0; i < windows; ++i) {
        const int64_t before = crawler.encoderTicks();
        EXPECT_TRUE(crawler.run(10));
        gains.push_back(crawler.encoderTicks() - before);
    }
    return gains;
}

/** The robot's servo status; `readings` keeps its readings. */
proto::ServoStatusInfo servoStatus(VirtualCrawler& crawler, firmware_test::ReplyDecoder& host,
                                   std::vector<uint8_t>& readings) {
    const auto replies = exchange(crawler, host, proto::makeCommand(proto::MessageType::GetServoStatus, nextSeq()));
    const Reply* r = find(replies, proto::MessageType::GetServoStatus, proto::FlagResponse);
    EXPECT_NE(r, nullptr);
    if (!r) return proto::ServoStatusInfo{};
    readings = r->data;
    proto::ServoStatusInfo s = r->message.servos;
    s.readings = readings.data();
    return s;
}

TEST(VirtualLabCrawler, AFrameAfterALongBurstOfGarbageIsAnswered) {
    // More line noise than simavr's receive FIFO holds: the bridge must wait for the USART instead of overrunning
    // it, or the frame after the burst is lost.
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(labOptions(false), error)) << error;
    ASSERT_TRUE(crawler.run(0.2));
    for (uint8_t fill : {uint8_t(0xFF), uint8_t(0x00)}) {
        const std::vector<uint8_t> burst(1000, fill);
        crawler.send(burst.data(), burst.size());
        firmware_test::ReplyDecoder host;
        const uint8_t seq = nextSeq();
        const auto replies = exchange(crawler, host, proto::makeCommand(proto::MessageType::GetServoStatus, seq));
        EXPECT_NE(find(replies, proto::MessageType::GetServoStatus, proto::FlagResponse), nullptr)
            << "after 1000 bytes of 0x" << std::hex << int(fill);
    }
}

TEST(VirtualLabCrawler, TheLabImageLearnsTheCarpetGaitFasterThanRealTime) {
    VirtualCrawler crawler;
    std::string error;
    VirtualCrawlerOptions o = labOptions(true);
    o.robotExploration = static_cast<int>(proto::Exploration::EpsilonGreedy);  // the paper's, as the prototype's figure
    ASSERT_TRUE(crawler.start(o, error)) << error;
    const auto wallStart = std::chrono::steady_clock::now();
    const std::vector<int64_t> gains = walk(crawler, 30, 2);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const uint64_t sweeps = crawler.marks().count;  // one value-iteration sweep per learned move
    const auto& bus = crawler.servoBus()->stats();
    std::printf(
        "lab gait: %lld %lld ticks per 10 s; %llu moves in %.0f s: %.1f ms per move, %.2f moves/s; "
        "bus %.0f bytes (%.0f out, %.0f in) and %.0f us of line time per move; %.0f s simulated in %.1f s\n",
        (long long)gains[0], (long long)gains[1], (unsigned long long)sweeps, crawler.seconds(),
        1000 * crawler.seconds() / sweeps, sweeps / crawler.seconds(),
        double(bus.bytesToServos + bus.bytesFromServos) / sweeps, double(bus.bytesToServos) / sweeps,
        double(bus.bytesFromServos) / sweeps, bus.busyMicroseconds / sweeps, crawler.seconds(), wall);
    // The prototype's learned 5x5 gait gains over 250 ticks per 10 s at 6.7 moves/s; the lab's moves take as long as
    // its servos need (about 90 ms, 11 moves/s), so the same gait gains more per 10 s.
    for (int64_t g : gains) EXPECT_GT(g, 400) << "ticks per 10 s after learning";
    EXPECT_GT(sweeps / crawler.seconds(), 9.0) << "moves per second";
    EXPECT_EQ(bus.lostToServos + bus.lostFromServos, 0u) << "the direction pin turned in time, every time";
    firmware_test::ReplyDecoder host;
    std::vector<uint8_t> readings;
    EXPECT_EQ(servoStatus(crawler, host, readings).faults, 0u);
}

TEST(VirtualLabCrawler, AServoThatStopsAnsweringIsReportedAndTheRobotRecovers) {
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(labOptions(true), error)) << error;
    firmware_test::ReplyDecoder host;
    ASSERT_TRUE(crawler.run(0.2));
    exchange(crawler, host, proto::makeSetTelemetry(7, true));
    ASSERT_TRUE(crawler.run(5));
    host.push(crawler.receive());
    crawler.servoBus()->servo(1).setPowered(false);  // the hand's cable comes loose
    ASSERT_TRUE(crawler.run(0.5));
    const std::vector<Reply> during = host.push(crawler.receive());
    const Reply* report = find(during, proto::MessageType::GetServoStatus, proto::FlagUnsolicited);
    ASSERT_NE(report, nullptr) << "an unsolicited fault report";
    EXPECT_EQ(report->message.servos.lastFault, static_cast<uint8_t>(proto::ServoFaultKind::NoAnswer));
    EXPECT_EQ(report->message.servos.lastFaultServo, 2);
    const uint32_t stepsWithout = steps(crawler, host);
    ASSERT_TRUE(crawler.run(2));
    EXPECT_EQ(steps(crawler, host), stepsWithout) << "no step without the hand";
    std::vector<uint8_t> readings;
    const proto::ServoStatusInfo s = servoStatus(crawler, host, readings);
    EXPECT_GE(s.faults, 1u);
    EXPECT_EQ(proto::servoReading(s, 1).flags & proto::ServoAnswering, 0);

    crawler.servoBus()->servo(1).setPowered(true);  // plugged in again: it powers on with its torque off
    const int64_t before = crawler.encoderTicks();
    ASSERT_TRUE(crawler.run(10));
    EXPECT_GT(steps(crawler, host), stepsWithout + 50) << "walking again";
    EXPECT_GT(crawler.encoderTicks() - before, 100) << "and forward";
    EXPECT_EQ(crawler.servoBus()->servo(1).byte(crawlerlab::core::ax12::TorqueEnable), 1);
}

TEST(VirtualLabCrawler, AStalledServoIsReportedItsMovesAreNotLearnedAndTheRobotRecovers) {
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(labOptions(true), error)) << error;
    firmware_test::ReplyDecoder host;
    ASSERT_TRUE(crawler.run(0.2));
    exchange(crawler, host, proto::makeSetTelemetry(7, true));
    ASSERT_TRUE(crawler.run(5));
    host.push(crawler.receive());
    const uint32_t stepsBefore = steps(crawler, host);
    crawler.servoBus()->resist(0, 3.0);  // a hand holds the arm: 3 N m, beyond its 1.17 N m
    crawler.servoBus()->resist(1, 3.0);  // and the hand
    ASSERT_TRUE(crawler.run(2));
    const std::vector<Reply> during = host.push(crawler.receive());
    const Reply* report = find(during, proto::MessageType::GetServoStatus, proto::FlagUnsolicited);
    ASSERT_NE(report, nullptr) << "an unsolicited fault report";
    const uint8_t kind = report->message.servos.lastFault;
    EXPECT_TRUE(kind == static_cast<uint8_t>(proto::ServoFaultKind::Overload) ||
                kind == static_cast<uint8_t>(proto::ServoFaultKind::Stalled))
        << int(kind);
    int telemetry = 0;
    for (const Reply& r : during) telemetry += r.message.type == proto::MessageType::Telemetry;
    const uint32_t stepsHeld = steps(crawler, host);
    EXPECT_LE(stepsHeld - stepsBefore, static_cast<uint32_t>(telemetry) + 2u) << "only moves that ended were learned";
    EXPECT_LE(stepsHeld, stepsBefore + 3) << "the held joints make no step";
    crawler.servoBus()->resist(0, 0);
    crawler.servoBus()->resist(1, 0);
    ASSERT_TRUE(crawler.run(5));
    EXPECT_GT(steps(crawler, host), stepsHeld + 30) << "walking again";
    EXPECT_EQ(crawler.servoBus()->servo(0).word(crawlerlab::core::ax12::TorqueLimit), 1023) << "torque given back";
}

TEST(VirtualLabCrawler, EveryImageFitsItsMcuWithStackToSpare) {
    struct Image {
        const char* name;
        const char* elf;
        VirtualRobot robot;
        int rows;
        uint32_t flash, sram;  // the MCU's
    };
    const Image images[] = {
        {"prototype 5x5", CRAWLERLAB_FIRMWARE_ELF, VirtualRobot::Prototype, 5, 32768, 2048},
        {"prototype 10x10", CRAWLERLAB_FIRMWARE_10X10_ELF, VirtualRobot::Prototype, 10, 32768, 2048},
        {"lab 5x5", CRAWLERLAB_FIRMWARE_LAB_ELF, VirtualRobot::Lab, 5, 65536, 4096},
        {"lab 10x10", CRAWLERLAB_FIRMWARE_LAB_10X10_ELF, VirtualRobot::Lab, 10, 65536, 4096},
    };
    for (const Image& image : images) {
        VirtualCrawler crawler;
        VirtualCrawlerOptions o = labOptions(true);
        o.robot = image.robot;
        o.elf = image.elf;
        o.rows = o.cols = image.rows;
        std::string error;
        ASSERT_TRUE(crawler.start(o, error)) << error;
        // The deepest call chains: the sweep under the tick, UART and telemetry interrupts while walking, a
        // whole table read in chunks, the status replies.
        firmware_test::ReplyDecoder host;
        ASSERT_TRUE(crawler.run(0.1));  // the firmware's receiver is on
        exchange(crawler, host, proto::makeSetTelemetry(nextSeq(), true));
        ASSERT_TRUE(crawler.run(15));
        const uint16_t rewards = static_cast<uint16_t>(image.rows * image.rows * 4);
        exchange(crawler, host, proto::makeReadTable(nextSeq(), proto::TableId::Rewards, 0, rewards));
        exchange(crawler, host, proto::makeCommand(proto::MessageType::GetServoStatus, nextSeq()));
        exchange(crawler, host, proto::makeCommand(proto::MessageType::GetStatus, nextSeq()));
        ASSERT_TRUE(crawler.run(5));
        const auto& m = crawler.marks();
        ASSERT_GT(m.count, 20u);
        std::printf(
            "%s: flash %u B of %u; stack headroom %d B of %d (high-water mark after 20 s); sweep cycles min "
            "%llu mean %.0f max %llu\n",
            image.name, crawler.flashBytes(), image.flash, crawler.stackHeadroom(), crawler.stackSpace(),
            (unsigned long long)m.min, double(m.total) / m.count, (unsigned long long)m.max);
        EXPECT_LE(crawler.flashBytes(), image.flash) << image.name;
        EXPECT_GE(crawler.stackHeadroom(), 64) << image.name;
        EXPECT_LT(crawler.stackHeadroom(), int(image.sram)) << image.name << ": the paint was read";
    }
}

}  // namespace

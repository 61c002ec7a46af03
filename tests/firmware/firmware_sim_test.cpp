// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The real firmware ELF in simavr (firmware/sim/virtual_crawler.h): the shared
// protocol vectors against the host codec and against the running firmware,
// learning to crawl faster than real time, walking backwards with the invert
// switch, a simulated minute of garbage on the UART, and the cycle count of
// one value-iteration sweep (5x5 and 10x10 builds).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/rng.h"
#include "firmware/sim/virtual_crawler.h"
#include "firmware_test_support.h"

using crawlerlab::firmware::VirtualCrawler;
using crawlerlab::firmware::VirtualCrawlerOptions;
using firmware_test::Reply;
namespace proto = crawlerlab::core::protocol;

namespace {

struct Vector {
    std::string name;
    std::vector<uint8_t> bytes;
    std::map<std::string, std::string> fields;
};

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Vector> loadVectors() {
    std::ifstream in(CRAWLERLAB_SOURCE_DIR "/tests/data/protocol/vectors.txt");
    std::vector<Vector> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream parts(line);
        std::string name, hex, fields;
        std::getline(parts, name, '|');
        std::getline(parts, hex, '|');
        std::getline(parts, fields);
        Vector v;
        v.name = trim(name);
        std::istringstream h(hex);
        for (std::string byte; h >> byte;) v.bytes.push_back(static_cast<uint8_t>(std::stoul(byte, nullptr, 16)));
        std::istringstream f(fields);
        for (std::string kv; f >> kv;) {
            const size_t eq = kv.find('=');
            if (eq != std::string::npos) v.fields[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
        out.push_back(v);
    }
    return out;
}

const Vector* findVector(const std::vector<Vector>& vectors, const std::string& name) {
    for (const Vector& v : vectors)
        if (v.name == name) return &v;
    return nullptr;
}

VirtualCrawlerOptions options(bool autostart = false) {
    VirtualCrawlerOptions o;
    o.elf = CRAWLERLAB_FIRMWARE_ELF;
    o.autostart = autostart;
    o.resetLearning = true;
    return o;
}

std::vector<Reply> exchange(VirtualCrawler& crawler, firmware_test::ReplyDecoder& host,
                            const std::vector<uint8_t>& bytes, double seconds = 0.3) {
    crawler.send(bytes);
    EXPECT_TRUE(crawler.run(seconds));
    return host.push(crawler.receive());
}

TEST(FirmwareProtocol, TheHostCodecDecodesEveryVector) {
    const std::vector<Vector> vectors = loadVectors();
    ASSERT_GE(vectors.size(), 30u);
    for (const Vector& v : vectors) {
        firmware_test::ReplyDecoder decoder;
        const std::vector<Reply> replies = decoder.push(v.bytes);
        ASSERT_EQ(replies.size(), 1u) << v.name;
        EXPECT_EQ(std::to_string(replies[0].message.seq), v.fields.at("seq")) << v.name;
        EXPECT_EQ(std::to_string(replies[0].message.flags), v.fields.at("flags")) << v.name;
    }
}

TEST(FirmwareProtocol, TheFirmwareInSimavrAnswersEveryCommandVector) {
    const std::vector<Vector> vectors = loadVectors();
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(options(), error)) << error;
    ASSERT_TRUE(crawler.run(0.05));
    firmware_test::ReplyDecoder host;
    int commands = 0;
    for (const Vector& v : vectors) {
        if (v.fields.at("flags") != "0") continue;
        ++commands;
        std::vector<Reply> replies;
        for (const Reply& r : exchange(crawler, host, v.bytes))  // telemetry_on makes every step send a frame
            if (r.message.type != proto::MessageType::Telemetry) replies.push_back(r);
        ASSERT_FALSE(replies.empty()) << v.name;
        for (const Reply& r : replies) {
            EXPECT_TRUE(r.message.isResponse()) << v.name;
            EXPECT_EQ(std::to_string(r.message.seq), v.fields.at("seq")) << v.name;
        }
        const proto::Message& m = replies.back().message;
        if (v.name == "write_rewards_chunk") {  // offset 30 right after the Begin: the robot expects 0
            EXPECT_EQ(m.error.code, static_cast<uint8_t>(proto::ErrorCode::OutOfOrder));
            EXPECT_EQ(m.error.detail, 0);
        } else if (v.name == "write_rewards_commit") {
            EXPECT_EQ(m.error.code, static_cast<uint8_t>(proto::ErrorCode::Incomplete));
        } else if (v.name == "getServoStatus_command") {  // hobby servos say nothing back
            EXPECT_EQ(m.error.code, static_cast<uint8_t>(proto::ErrorCode::Unsupported));
        } else {
            EXPECT_FALSE(m.isNak()) << v.name << " code " << int(m.error.code);
        }
        if (v.name == "read_rewards_from_0") {
            size_t bytes = 0;
            for (const Reply& r : replies) bytes += r.data.size();
            EXPECT_EQ(bytes, 200u);  // 100 rewards in 4 chunks of at most 30
        }
    }
    EXPECT_GE(commands, 20);
    // Deterministic answers equal their vectors byte for byte (firmware 0.3.1, 5x5, every capability, 64).
    crawler.receive();
    crawler.send(findVector(vectors, "hello_command")->bytes);
    crawler.run(0.1);
    EXPECT_EQ(crawler.receive(), findVector(vectors, "hello_reply")->bytes);
    crawler.send(findVector(vectors, "startWalking_command")->bytes);
    crawler.run(0.1);
    EXPECT_EQ(crawler.receive(), findVector(vectors, "ack_start")->bytes);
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

/** The paper's epsilon-greedy (epsilon 0.1): the walking-speed figures below are its; the counter rule, the
 *  default, keeps trying rarely tried moves for longer (docs/performance.md, "Time to the gait"). */
VirtualCrawlerOptions paperRule(VirtualCrawlerOptions o) {
    o.robotExploration = static_cast<int>(proto::Exploration::EpsilonGreedy);
    return o;
}

TEST(VirtualCrawler, TheFirmwareLearnsToCrawlFasterThanRealTime) {
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(paperRule(options(true)), error)) << error;
    const auto wallStart = std::chrono::steady_clock::now();
    const std::vector<int64_t> gains = walk(crawler, 60, 3);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    // 66 moves per 10 s; the learned 5x5 gait gains about 7 ticks per move, epsilon = 0.1 costs some of it.
    for (int64_t g : gains) EXPECT_GT(g, 250) << "ticks per 10 s after learning";
    EXPECT_LT(wall, 90.0 / 3) << "at least 3x real time";
    std::printf("learned gait: %lld %lld %lld ticks per 10 s; 90 s simulated in %.1f s\n", (long long)gains[0],
                (long long)gains[1], (long long)gains[2], wall);
    // The robot's own distance counter c agrees with the encoder.
    firmware_test::ReplyDecoder host;
    const auto replies = exchange(crawler, host, firmware_test::encode(proto::makeCommand(proto::MessageType::ReadCounter, 9)), 0.05);
    ASSERT_FALSE(replies.empty());
    EXPECT_NEAR(replies.back().message.counter, crawler.encoderTicks(), 30);
}

TEST(VirtualCrawler, WithTheInvertSwitchItWalksBackwards) {
    VirtualCrawler crawler;
    VirtualCrawlerOptions o = options(true);
    o.invert = true;
    std::string error;
    ASSERT_TRUE(crawler.start(o, error)) << error;
    const std::vector<int64_t> gains = walk(crawler, 60, 3);
    for (int64_t g : gains) EXPECT_LT(g, -100) << "ticks per 10 s after learning";
    std::printf("inverted: %lld %lld %lld ticks per 10 s\n", (long long)gains[0], (long long)gains[1],
                (long long)gains[2]);
}

TEST(VirtualCrawler, ItSurvivesAMinuteOfGarbageAndAnswersTheNextCommand) {
    VirtualCrawler crawler;
    std::string error;
    ASSERT_TRUE(crawler.start(paperRule(options(true)), error)) << error;
    ASSERT_TRUE(crawler.run(20));
    crawlerlab::core::Rng rng(2024);
    const int64_t before = crawler.encoderTicks();
    const uint64_t sweepsBefore = crawler.marks().count;
    for (int second = 0; second < 60; ++second) {
        std::vector<uint8_t> garbage(1920);  // the line's full rate: 1920 bytes per second
        for (uint8_t& b : garbage) b = static_cast<uint8_t>(rng.next());
        crawler.send(garbage);
        ASSERT_TRUE(crawler.run(1));
    }
    while (!crawler.sendQueueEmpty()) ASSERT_TRUE(crawler.run(0.1));
    EXPECT_GT(crawler.marks().count - sweepsBefore, 350u) << "one sweep per move: it kept walking";
    EXPECT_GT(crawler.encoderTicks() - before, 1000) << "and kept moving forward";
    crawler.receive();
    firmware_test::ReplyDecoder host;
    const auto replies =
        exchange(crawler, host, firmware_test::encode(proto::makeCommand(proto::MessageType::GetStatus, 42)), 0.1);
    ASSERT_FALSE(replies.empty());
    EXPECT_EQ(replies.back().message.type, proto::MessageType::GetStatus);
    EXPECT_EQ(replies.back().message.seq, 42);
    EXPECT_TRUE(replies.back().message.status.mode & proto::ModeWalking);
}

TEST(VirtualCrawler, OneValueIterationSweepIsMeasuredFor5x5And10x10) {
    struct Build {
        const char* elf;
        int rows, cols;
    };
    for (const Build& b : {Build{CRAWLERLAB_FIRMWARE_ELF, 5, 5}, Build{CRAWLERLAB_FIRMWARE_10X10_ELF, 10, 10}}) {
        VirtualCrawler crawler;
        VirtualCrawlerOptions o = options(true);
        o.elf = b.elf;
        o.rows = b.rows;
        o.cols = b.cols;
        std::string error;
        ASSERT_TRUE(crawler.start(o, error)) << error;
        ASSERT_TRUE(crawler.run(20));
        const auto& m = crawler.marks();
        ASSERT_GT(m.count, 50u);
        std::printf("%dx%d sweep cycles: min %llu mean %.0f max %llu over %llu sweeps\n", b.rows, b.cols,
                    (unsigned long long)m.min, double(m.total) / m.count, (unsigned long long)m.max,
                    (unsigned long long)m.count);
        // Target (docs/performance.md, "Firmware"): 16 000 cycles (1 ms) for 5x5, the worst sweep included (the one after a reset or a
        // change of gamma recomputes the gamma V table). Measured 9 100 / 11 600 (docs/performance.md, "Firmware").
        if (b.rows == 5) {
            EXPECT_LE(m.max, 16000u);
        }
    }
}

}  // namespace

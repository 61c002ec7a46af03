// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// RobotLink without a serial port: the transport runs the virtual crawler in
// this thread on its simulated clock, so timeouts, retries and the line-rate
// figure do not depend on how loaded the machine is.
#include "robotlink/robot_link.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "firmware/sim/virtual_crawler.h"
#include "tests/robot/sim_transport.h"

namespace crawlerlab::robot {
namespace {

using firmware::VirtualCrawler;

using crawlerlab::robot::testing::SimTransport;

struct Robot {
    explicit Robot(double drop = 0, double corrupt = 0) {
        firmware::VirtualCrawlerOptions o;
        o.elf = CRAWLERLAB_FIRMWARE_ELF;
        o.dropRate = drop;
        o.corruptRate = corrupt;
        o.noiseSeed = 7;
        std::string error;
        started = crawler.start(o, error);
        EXPECT_TRUE(started) << error;
        // Bytes sent while the firmware still boots are lost (a retry would cover it; the clean test counts none).
        if (started) crawler.run(0.2);
    }
    VirtualCrawler crawler;
    SimTransport transport{crawler};
    bool started = false;
};

std::vector<uint8_t> pattern(proto::TableId table, uint16_t count, int salt) {
    std::vector<uint8_t> bytes(count * proto::tableElementSize(static_cast<uint8_t>(table)));
    for (uint16_t i = 0; i < count; ++i) {
        if (table == proto::TableId::Rewards)
            proto::writeU16(&bytes[i * 2], static_cast<uint16_t>(i * 37 - 900 + salt));
        else
            proto::writeU32(&bytes[i * 4], static_cast<uint32_t>((i * 7919 - 50000 + salt) * 13));
    }
    return bytes;
}

TEST(RobotLink, EveryCommandOnACleanLink) {
    Robot robot;
    ASSERT_TRUE(robot.started);
    RobotLink link(robot.transport);
    const proto::HelloInfo h = link.hello();
    EXPECT_EQ(h.rows, 5);
    EXPECT_EQ(h.cols, 5);
    EXPECT_GE(h.maxPayload, proto::kMinPayload);
    link.setParameter(proto::MessageType::SetGamma, proto::toQ15(0.8f));
    link.setParameter(proto::MessageType::SetEpsilon, proto::toQ15(0.25f));
    link.setParameter(proto::MessageType::SetAlpha, proto::toQ15(0.3f));
    link.setAlgorithm(proto::Algorithm::QLearning);
    proto::StatusInfo s = link.status();
    EXPECT_EQ(s.gamma, proto::toQ15(0.8f));
    EXPECT_EQ(s.epsilon, proto::toQ15(0.25f));
    EXPECT_EQ(s.alpha, proto::toQ15(0.3f));
    EXPECT_EQ(s.algorithm, 1);
    link.setAlgorithm(proto::Algorithm::ValueIteration);
    link.setTelemetry(true);
    link.simple(proto::MessageType::StartWalking);
    proto::StepReport step;
    int reports = 0;
    while (reports < 5 && link.nextTelemetry(step, 3000)) ++reports;
    EXPECT_EQ(reports, 5);
    link.simple(proto::MessageType::StopWalking);
    link.setTelemetry(false);
    EXPECT_TRUE(link.status().steps > 0);
    link.simple(proto::MessageType::ResetCounter);
    EXPECT_EQ(link.readCounter(), 0);
    // gamma = 1 is refused (docs/protocol.md), as a NAK and not as a lost link.
    try {
        link.setParameter(proto::MessageType::SetGamma, proto::kQ15One);
        ADD_FAILURE() << "gamma = 1 was accepted";
    } catch (const LinkError& e) {
        EXPECT_EQ(e.kind, LinkError::Kind::Nak);
        EXPECT_EQ(e.code, static_cast<uint8_t>(proto::ErrorCode::OutOfRange));
    }
    EXPECT_EQ(link.stats().framesRetried, 0u);
}

TEST(RobotLink, TablesWrittenAreReadBackEqualAndTheFigureIsNearLineRate) {
    Robot robot;
    ASSERT_TRUE(robot.started);
    RobotLink link(robot.transport);
    link.hello();
    const auto r = pattern(proto::TableId::Rewards, link.tableSize(proto::TableId::Rewards), 1);
    const auto v = pattern(proto::TableId::Values, link.tableSize(proto::TableId::Values), 2);
    link.writeTable(proto::TableId::Rewards, r);
    link.writeTable(proto::TableId::Values, v);
    const double start = robot.transport.nowMs();
    EXPECT_EQ(link.readTable(proto::TableId::Values), v);
    EXPECT_EQ(link.readTable(proto::TableId::Rewards), r);
    const double ms = robot.transport.nowMs() - start;
    const double lineMs = (r.size() + v.size()) * 10 * 1000.0 / 19200;
    std::printf("download of V and R (5x5): %.1f ms simulated, payload at line rate %.1f ms, ratio %.2f\n", ms, lineMs,
                ms / lineMs);
    EXPECT_LT(ms / lineMs, 1.6);
}

TEST(RobotLink, OnANoisyRadioEveryCommandCompletesAndNothingCorruptIsApplied) {
    Robot robot(0.01, 0.01);
    ASSERT_TRUE(robot.started);
    LinkOptions options;
    options.retries = 30;  // at 2 % byte loss the documented 6 attempts lose about one command in a hundred
    RobotLink link(robot.transport, options);
    link.hello();
    for (int round = 0; round < 3; ++round) {
        const auto r = pattern(proto::TableId::Rewards, link.tableSize(proto::TableId::Rewards), round * 11);
        const auto v = pattern(proto::TableId::Values, link.tableSize(proto::TableId::Values), round * 5);
        link.writeTable(proto::TableId::Rewards, r);
        link.writeTable(proto::TableId::Values, v);
        EXPECT_EQ(link.readTable(proto::TableId::Rewards), r);
        EXPECT_EQ(link.readTable(proto::TableId::Values), v);
        const uint16_t gamma = static_cast<uint16_t>(20000 + round * 1111);
        link.setParameter(proto::MessageType::SetGamma, gamma);
        EXPECT_EQ(link.status().gamma, gamma);
    }
    const LinkStats s = link.stats();
    std::printf("noisy link: good %llu, bad %llu, retried %llu\n", (unsigned long long)s.framesGood,
                (unsigned long long)s.framesBad, (unsigned long long)s.framesRetried);
    EXPECT_GT(s.framesBad, 0u);
    EXPECT_GT(s.framesRetried, 0u);
}

TEST(RobotLink, ASilentRobotIsReportedDisconnected) {
    Robot robot;
    ASSERT_TRUE(robot.started);
    RobotLink link(robot.transport);
    link.hello();
    robot.crawler.run(0.05);
    robot.transport.alive = false;  // the port went away
    try {
        link.readTable(proto::TableId::Rewards);
        ADD_FAILURE() << "no error";
    } catch (const LinkError& e) {
        EXPECT_EQ(e.kind, LinkError::Kind::Disconnected);
        EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos);
    }
}

}  // namespace
}  // namespace crawlerlab::robot

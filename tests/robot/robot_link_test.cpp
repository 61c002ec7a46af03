// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// RobotLink without a serial port: the transport runs the virtual crawler in
// this thread on its simulated clock, so timeouts, retries and the line-rate
// figure do not depend on how loaded the machine is.
#include "robotlink/robot_link.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>
#include <cstdio>
#include <limits>

#include "firmware/sim/virtual_crawler.h"
#include "robotlink/table_json.h"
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

// NaN passes a plain range check: it must not reach the robot as γ = 0.
TEST(RobotTables, AParameterIsANumberInZeroToOne) {
    QString why;
    EXPECT_EQ(parameterToQ15(0, &why), 0);
    EXPECT_EQ(parameterToQ15(0.5, &why), 16384);
    EXPECT_EQ(parameterToQ15(1, &why), 32768);
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -0.001, 1.001})
        EXPECT_FALSE(parameterToQ15(bad, &why)) << bad;
}

TEST(RobotTables, AValueIsHeldOnlyInsideQ16Point16) {
    EXPECT_EQ(valueToQ16(-32768), std::numeric_limits<int32_t>::min());
    EXPECT_EQ(valueToQ16(2147483647 / 65536.0), std::numeric_limits<int32_t>::max());
    EXPECT_EQ(valueToQ16(1 / 65536.0), 1);
    EXPECT_EQ(valueToQ16(0.7 / 65536.0), 1);  // the nearer step
    EXPECT_FALSE(valueToQ16(32767.9999999));  // 2^31 after rounding: it wrapped to -32768 once
    EXPECT_FALSE(valueToQ16(-32768.00001));
    EXPECT_FALSE(valueToQ16(std::nan("")));
}

// `get --out` then `put`: the JSON a download writes goes back to the robot bit for bit, at every extreme it holds.
TEST(RobotTables, EveryTableTheRobotHoldsGoesToJsonAndBackBitForBit) {
    Robot robot;
    ASSERT_TRUE(robot.started);
    RobotLink link(robot.transport);
    const proto::HelloInfo h = link.hello();
    std::vector<uint8_t> r(link.tableSize(proto::TableId::Rewards) * 2), v(link.tableSize(proto::TableId::Values) * 4);
    const int16_t rewards[] = {std::numeric_limits<int16_t>::min(), std::numeric_limits<int16_t>::max(), 0, -1, 1};
    const int32_t values[] = {std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(), 0, -1, 1};
    for (size_t i = 0; i < r.size() / 2; ++i) proto::writeU16(&r[i * 2], static_cast<uint16_t>(rewards[i % 5]));
    for (size_t i = 0; i < v.size() / 4; ++i)
        // In unsigned arithmetic, which wraps: int32 min minus i would overflow.
        proto::writeU32(&v[i * 4], static_cast<uint32_t>(values[i % 5]) - static_cast<uint32_t>(i));
    proto::writeU32(&v[0], static_cast<uint32_t>(std::numeric_limits<int32_t>::min()));
    link.writeTable(proto::TableId::Rewards, r);
    link.writeTable(proto::TableId::Values, v);
    const std::vector<uint8_t> readR = link.readTable(proto::TableId::Rewards),
                               readV = link.readTable(proto::TableId::Values);
    ASSERT_EQ(readR, r);
    ASSERT_EQ(readV, v);
    // As a file: the text get --out writes, read back as put reads it.
    const QByteArray text = QJsonDocument(tablesToJson(h.rows, h.cols, readR, readV)).toJson();
    const QJsonObject file = QJsonDocument::fromJson(text).object();
    QString why;
    const auto backR = tableFromJson(file["rewards"], proto::TableId::Rewards, h.cols, &why);
    ASSERT_TRUE(backR) << why.toStdString();
    const auto backV = tableFromJson(file["values"], proto::TableId::Values, h.cols, &why);
    ASSERT_TRUE(backV) << why.toStdString();
    EXPECT_EQ(*backR, r);
    EXPECT_EQ(*backV, v);
    EXPECT_EQ(file["values"].toArray()[0].toDouble(), -32768.0);
    link.writeTable(proto::TableId::Values, *backV);
    EXPECT_EQ(link.readTable(proto::TableId::Values), v);
}

}  // namespace
}  // namespace crawlerlab::robot

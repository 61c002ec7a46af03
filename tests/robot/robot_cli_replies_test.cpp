// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli robot against answers the firmware never gives (FakeRobot): an unknown robot kind, a lab robot
// without its servo capability. Each is reported in words that fit it.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"
#include "tests/robot/fake_robot.h"

namespace crawlerlab::testing {
namespace {

namespace proto = firmware_test::proto;

/** A robot that answers Hello with `kind` and `capabilities`, and nothing else. */
FakeRobot::Answer helloOnly(uint8_t kind, uint16_t capabilities) {
    return [=](const proto::Message& m) {
        return m.type == proto::MessageType::Hello ? FakeRobot::hello(m.seq, kind, capabilities)
                                                   : std::vector<uint8_t>{};
    };
}

CliResult robot(const QString& port, const QStringList& args) {
    return runCli(QStringList{"robot", "--port", port, "--timeout", "300", "--retries", "1"} + args);
}

TEST(RobotCliReplies, AnUnknownRobotKindIsShownAsItsNumber) {
    FakeRobot fake(helloOnly(7, 0x005f));
    ASSERT_FALSE(fake.port.isEmpty());
    CliResult r = robot(fake.port, {"hello", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json()["robot_kind"].isDouble()) << r.out.toStdString();
    EXPECT_EQ(r.json()["robot_kind"].toInt(), 7);
    r = robot(fake.port, {"hello"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("kind 7 (unknown)")) << r.out.toStdString();
    EXPECT_FALSE(r.out.contains("kind kind")) << r.out.toStdString();
}

TEST(RobotCliReplies, ALabRobotWithoutTheServoCapabilityIsNotTakenForThePrototype) {
    FakeRobot fake(helloOnly(static_cast<uint8_t>(proto::RobotKind::Lab), 0x005f & ~proto::CapServoBus));
    ASSERT_FALSE(fake.port.isEmpty());
    const CliResult r = robot(fake.port, {"servos"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("this robot (lab) does not report its servos (firmware without capability 0x0040)"))
        << r.err.toStdString();
    EXPECT_FALSE(r.err.contains("hobby servos")) << r.err.toStdString();
}

TEST(RobotCliReplies, AMalformedReplyIsReportedAsSuchNotAsSilence) {
    // A Hello with a kind byte of 0 (the prototype sends no kind byte): checked on the wire, refused by its layout.
    FakeRobot fake([](const proto::Message& m) {
        return m.type == proto::MessageType::Hello ? FakeRobot::withPayloadByte(FakeRobot::hello(m.seq, 1, 0x5f), 13, 0)
                                                   : std::vector<uint8_t>{};
    });
    ASSERT_FALSE(fake.port.isEmpty());
    const CliResult r = robot(fake.port, {"hello"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("malformed reply")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("out of range")) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains("no answer")) << r.err.toStdString();
}

}  // namespace
}  // namespace crawlerlab::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The frame check negotiated in the Hello, against the real firmware in simavr:
// both ends switch to the CRC-32 after it, a later session finds a robot left
// on the CRC-32, and a host that offers nothing keeps the CRC-16.
#include <gtest/gtest.h>

#include "firmware/sim/virtual_crawler.h"
#include "robotlink/robot_link.h"
#include "tests/robot/sim_transport.h"

namespace crawlerlab::robot {
namespace {

using crawlerlab::robot::testing::SimTransport;

struct SimRobot {
    SimRobot() {
        firmware::VirtualCrawlerOptions o;
        o.elf = CRAWLERLAB_FIRMWARE_ELF;
        std::string error;
        started = crawler.start(o, error);
        EXPECT_TRUE(started) << error;
        if (started) crawler.run(0.2);
    }
    firmware::VirtualCrawler crawler;
    SimTransport transport{crawler};
    bool started = false;
};

}  // namespace

TEST(RobotFrameCheck, BothEndsSwitchToTheCrc32AndALaterSessionFindsIt) {
    SimRobot robot;
    ASSERT_TRUE(robot.started);
    RobotLink first(robot.transport);
    EXPECT_NE(first.hello().capabilities & proto::CapCrc32, 0);
    EXPECT_EQ(first.frameCheck(), proto::FrameCheck::Crc32);
    EXPECT_EQ(first.readCounter(), 0);
    EXPECT_EQ(first.readTable(proto::TableId::Values).size(), 25u * 4);
    EXPECT_EQ(first.stats().framesRetried, 0u);

    // A new host process starts on the CRC-16; the robot, still on the CRC-32, answers its second attempt.
    RobotLink second(robot.transport);
    second.hello();
    EXPECT_EQ(second.frameCheck(), proto::FrameCheck::Crc32);
    EXPECT_EQ(second.stats().framesRetried, 1u) << "the CRC-16 Hello is dropped, the CRC-32 one answered";
    EXPECT_EQ(second.readCounter(), 0);
    EXPECT_EQ(second.stats().framesBad, 0u);
}

TEST(RobotFrameCheck, AHostThatOffersNothingKeepsTheCrc16) {
    SimRobot robot;
    ASSERT_TRUE(robot.started);
    LinkOptions options;
    options.offerCrc32 = false;
    RobotLink old(robot.transport, options);
    EXPECT_NE(old.hello().capabilities & proto::CapCrc32, 0) << "the robot can; the host did not ask";
    EXPECT_EQ(old.frameCheck(), proto::FrameCheck::Crc16);
    EXPECT_EQ(old.readCounter(), 0);
    // The next session that offers it switches the robot over. A host of before the CRC-32 then finds no robot
    // until the robot is reset (docs/protocol.md, "Frame check").
    RobotLink offering(robot.transport);
    offering.hello();
    EXPECT_EQ(offering.frameCheck(), proto::FrameCheck::Crc32);
    EXPECT_EQ(offering.stats().framesRetried, 0u);
    RobotLink plain(robot.transport, options);
    EXPECT_THROW(plain.hello(), LinkError);
}

}  // namespace crawlerlab::robot

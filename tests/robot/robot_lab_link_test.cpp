// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The host's link to the laboratory crawler (the lab image in simavr with its
// two simulated AX-12s), in-process on the simulated clock: Hello names the
// robot kind, GetServoStatus reads the servos and the prototype refuses it,
// and a fault report the robot sends on its own reaches the host.
#include <gtest/gtest.h>

#include "core/dynamixel/dynamixel_packet.h"
#include "firmware/sim/lab_servo_bus.h"
#include "robotlink/robot_link.h"
#include "tests/robot/sim_transport.h"

namespace crawlerlab::robot {
namespace {

using crawlerlab::robot::testing::SimTransport;
using firmware::VirtualCrawler;
using firmware::VirtualRobot;
namespace dxl = core::dynamixel;

struct Robot {
    explicit Robot(VirtualRobot kind) {
        firmware::VirtualCrawlerOptions o;
        o.robot = kind;
        o.elf = kind == VirtualRobot::Lab ? CRAWLERLAB_FIRMWARE_LAB_ELF : CRAWLERLAB_FIRMWARE_ELF;
        o.resetLearning = true;
        std::string error;
        started = crawler.start(o, error);
        EXPECT_TRUE(started) << error;
        if (started) crawler.run(0.2);  // bytes sent while the firmware boots are lost
    }
    VirtualCrawler crawler;
    SimTransport transport{crawler};
    bool started = false;
};

TEST(RobotLabLink, HelloNamesTheRobotKindAndItsServoBus) {
    Robot lab(VirtualRobot::Lab), prototype(VirtualRobot::Prototype);
    ASSERT_TRUE(lab.started && prototype.started);
    RobotLink toLab(lab.transport), toPrototype(prototype.transport);
    const proto::HelloInfo l = toLab.hello(), p = toPrototype.hello();
    EXPECT_EQ(l.robotKind, static_cast<uint8_t>(proto::RobotKind::Lab));
    EXPECT_EQ(robotKindName(l.robotKind), "lab");
    EXPECT_TRUE(l.capabilities & proto::CapServoBus);
    EXPECT_EQ(l.maxPayload, 128);
    // The prototype's Hello has no kind byte: the host takes it for the prototype.
    EXPECT_EQ(p.robotKind, static_cast<uint8_t>(proto::RobotKind::Prototype));
    EXPECT_EQ(robotKindName(p.robotKind), "prototype");
    EXPECT_FALSE(p.capabilities & proto::CapServoBus);
}

TEST(RobotLabLink, TheServoStatusIsReadAndThePrototypeRefusesIt) {
    Robot lab(VirtualRobot::Lab), prototype(VirtualRobot::Prototype);
    ASSERT_TRUE(lab.started && prototype.started);
    RobotLink toLab(lab.transport), toPrototype(prototype.transport);
    toLab.hello();
    toPrototype.hello();
    lab.crawler.run(0.5);
    const ServoStatus s = toLab.servoStatus();
    ASSERT_EQ(s.servos.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(s.servos[k].id, k + 1);
        EXPECT_TRUE(s.servos[k].flags & proto::ServoAnswering);
        EXPECT_TRUE(s.servos[k].flags & proto::ServoTorqueOn);
        EXPECT_NEAR(s.servos[k].voltage, 111, 3);
    }
    EXPECT_EQ(s.faults, 0u);
    try {
        toPrototype.servoStatus();
        ADD_FAILURE() << "the prototype answered GetServoStatus";
    } catch (const LinkError& e) {
        EXPECT_EQ(e.kind, LinkError::Kind::Nak);
        EXPECT_EQ(e.code, static_cast<uint8_t>(proto::ErrorCode::Unsupported));
    }
    EXPECT_EQ(toPrototype.status().mode & proto::ModeWalking, 0) << "the link goes on after the refusal";
}

TEST(RobotLabLink, AFaultTheRobotReportsReachesTheHostAndARemoteStepNamesIt) {
    Robot lab(VirtualRobot::Lab);
    ASSERT_TRUE(lab.started);
    RobotLink link(lab.transport);
    link.hello();
    link.setTelemetry(true);
    lab.crawler.servoBus()->resist(1, 3.0);  // the hand held: it cannot move
    try {
        link.remoteStep(2);  // left: a hand move
        ADD_FAILURE() << "a held servo made its step";
    } catch (const LinkError& e) {
        EXPECT_EQ(e.code, static_cast<uint8_t>(proto::ErrorCode::ServoFault));
        EXPECT_EQ(std::string(e.what()), "servo fault: hand (ID 2): overload");
    }
    ServoStatus report;
    bool reported = false;
    for (int i = 0; i < 10 && !reported; ++i) {
        proto::StepReport ignored;
        link.nextTelemetry(ignored, 100);  // receives whatever came, fault reports included
        reported = link.nextServoFault(report);
    }
    ASSERT_TRUE(reported);
    EXPECT_EQ(describeServoFault(report.lastFault, report.lastFaultServo, report.lastFaultError),
              "hand (ID 2): overload")
        << "the fault is the overload bit: not named twice";
    EXPECT_EQ(describeServoFault(report.lastFault, 1, dxl::ErrorOverload | dxl::ErrorOverheating),
              "arm (ID 1): overload (overheating)");
    EXPECT_GE(link.stats().servoFaults, 1u);
    lab.crawler.servoBus()->resist(1, 0);
    lab.crawler.run(1);
    const proto::StepReport step = link.remoteStep(2);  // Busy while it recovers is retried by the link
    EXPECT_EQ(step.nextState, step.state - 1);
}

}  // namespace
}  // namespace crawlerlab::robot

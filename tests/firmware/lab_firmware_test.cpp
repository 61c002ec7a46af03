// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The lab board's firmware logic (firmware/app/servo_joints.h) on the fake HAL
// with two simulated AX-12s on its bus (lab_bus_fixture.h): a move is one
// SYNC_WRITE and lasts as long as the servos need; the robot learns the carpet
// gait; a servo that stops answering, a servo held so that it stalls, a lost
// SYNC_WRITE and damaged answers are noticed, reported and recovered from, and
// a faulted move is not learned.
#include "tests/firmware/lab_bus_fixture.h"

using namespace lab_test;
namespace dxl = crawlerlab::core::dynamixel;
using Fixture = LabFixture;

namespace {

const uint8_t kOverload = static_cast<uint8_t>(proto::ServoFaultKind::Overload);
const uint8_t kNoAnswer = static_cast<uint8_t>(proto::ServoFaultKind::NoAnswer);

TEST_F(Fixture, HelloSaysTheLabRobotWithItsServoBus) {
    const auto replies = exchange(proto::makeCommand(proto::MessageType::Hello, seq_));
    ASSERT_EQ(replies.size(), 1u);
    const proto::HelloInfo& h = replies[0].message.hello;
    EXPECT_EQ(h.robotKind, static_cast<uint8_t>(proto::RobotKind::Lab));
    EXPECT_EQ(h.capabilities, 0x1F | proto::CapExploration | proto::CapServoBus | proto::CapCrc32);
    EXPECT_EQ(h.maxPayload, 128);
}

TEST_F(Fixture, AtPowerUpTheServosAreConfiguredAndStandAtTheStartCell) {
    EXPECT_EQ(cell_, firmware::Robot::startCell());
    EXPECT_TRUE(robot_->joints().ready());
    // Broadcast writes: answers to PING and READ only, 10 us return delay, torque on.
    for (auto& s : servos_) {
        EXPECT_EQ(s->byte(core::ax12::StatusReturnLevel), 1);
        EXPECT_EQ(s->byte(core::ax12::ReturnDelayTime), firmware::kServoReturnDelay);
        EXPECT_EQ(s->byte(core::ax12::TorqueEnable), 1);
    }
}

TEST_F(Fixture, AMoveIsOneSyncWriteAndEndsWhenBothServosHaveArrived) {
    const size_t from = sent_.size();
    const uint32_t start = now_;
    exchange(proto::makeRemoteStep(seq_++, core::Up), 0);
    std::vector<Reply> replies;
    while (replies.empty() && now_ - start < 1000) {
        tick();
        replies = received();
    }
    ASSERT_EQ(replies.size(), 1u);
    ASSERT_FALSE(replies[0].message.isNak());
    const uint32_t took = now_ - start;
    // The first packet of the move: SYNC_WRITE of both goal positions, to the broadcast ID.
    ASSERT_GT(sent_.size(), from);
    const std::vector<uint8_t>& sync = sent_[from].bytes;
    ASSERT_GE(sync.size(), 14u);
    EXPECT_EQ(sync[2], dxl::kBroadcastId);
    EXPECT_EQ(sync[4], static_cast<uint8_t>(dxl::Instruction::SyncWrite));
    EXPECT_EQ(sync[5], core::ax12::GoalPosition);
    const uint16_t next = robot_->state();
    EXPECT_EQ(sync[7], firmware::kArmServoId);
    EXPECT_EQ(dxl::word(&sync[8]), firmware::armGoal(next));
    EXPECT_EQ(sync[10], firmware::kHandServoId);
    EXPECT_EQ(dxl::word(&sync[11]), firmware::handGoal(next));
    // Up is one row of the arm: 51 position units = 15 degrees. At the e-Manual's 59 rpm (12 V) scaled to the
    // 11.1 V supply that is 15 / (59 * 11.1 / 12 * 6) s = 46 ms; the move ends within a few polls of it, far
    // from the prototype's fixed 150 ms.
    std::printf("one row of the arm: %u ms\n", took);
    EXPECT_GE(took, 40u);
    EXPECT_LE(took, 75u);
    EXPECT_EQ(cellOfServos(), next);
}

TEST_F(Fixture, AServoThatStopsShortOfItsGoalUnderLoadHasArrived) {
    // 0.3 N m lifting the arm while it moves down: inside its compliance slope its torque stops beating the load
    // a unit or two short of the goal, where it stands with MOVING = 1 and Present Speed 0.
    load_[0] = 0.3;
    const auto replies = exchange(proto::makeRemoteStep(seq_++, core::Up), 300);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_FALSE(replies[0].message.isNak()) << int(replies[0].message.error.code);
    EXPECT_EQ(servos_[0]->byte(core::ax12::Moving), 1);
    EXPECT_EQ(robot_->joints().faults(), 0u);
}

TEST_F(Fixture, WalkingLearnsAGaitThatMovesTheCounterSteadilyForward) {
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 400; ++i) run_one_step();
    const int32_t before = robot_->counter();
    for (int i = 0; i < 100; ++i) run_one_step();
    // As on the prototype: the best 5x5 gait gains about 7 counts per step, epsilon = 0.1 costs some of it.
    EXPECT_GT(robot_->counter() - before, 300);
    EXPECT_EQ(robot_->joints().faults(), 0u);
}

TEST_F(Fixture, AServoThatStopsAnsweringIsReportedAndTheRobotRecovers) {
    exchange(proto::makeSetTelemetry(seq_++, true));
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 20; ++i) run_one_step();
    received();
    servos_[1]->setPowered(false);  // the hand's cable comes loose
    idle_for(500);
    const uint32_t steps = robot_->steps();
    bool reported = false;
    for (const Reply& r : received())
        if (r.message.type == proto::MessageType::GetServoStatus && (r.message.flags & proto::FlagUnsolicited)) {
            reported = true;
            EXPECT_EQ(r.message.servos.lastFault, kNoAnswer);
            EXPECT_EQ(r.message.servos.lastFaultServo, firmware::kHandServoId);
        }
    EXPECT_TRUE(reported) << "an unsolicited fault report";
    idle_for(1000);
    EXPECT_EQ(robot_->steps(), steps) << "no step while a servo is missing";
    const Reply status = servoStatus();
    EXPECT_GE(status.message.servos.faults, 1u);
    EXPECT_GT(status.message.servos.timeouts, 0u);
    EXPECT_EQ(reading(status, 1).flags & proto::ServoAnswering, 0);
    EXPECT_NE(reading(status, 0).flags & proto::ServoAnswering, 0);

    servos_[1]->setPowered(true);  // plugged in again: torque off, as at power-on
    idle_for(500);
    EXPECT_EQ(servos_[1]->byte(core::ax12::TorqueEnable), 1) << "configured again";
    for (int i = 0; i < 20; ++i) run_one_step();
    EXPECT_GE(robot_->steps(), steps + 20);
    EXPECT_NE(reading(servoStatus(), 1).flags & proto::ServoAnswering, 0);
}

TEST_F(Fixture, AHeldServoStallsAndItsMoveIsReportedAndNotLearned) {
    resist_[1] = 3.0;  // a hand holds the hand joint: 3 N m, far beyond the 1.17 N m it can give
    const std::vector<int16_t> before(robot_->learner().rewards(), robot_->learner().rewards() + firmware::kStates * 4);
    const uint32_t start = now_;
    exchange(proto::makeRemoteStep(seq_++, core::Left), 0);
    std::vector<Reply> replies;
    while (replies.empty() && now_ - start < 2000) {
        tick();
        replies = received();
    }
    ASSERT_EQ(replies.size(), 1u);
    ASSERT_TRUE(replies[0].message.isNak());
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::ServoFault));
    EXPECT_EQ(replies[0].message.error.detail, (kOverload << 8) | firmware::kHandServoId);
    EXPECT_EQ(robot_->state(), firmware::Robot::startCell()) << "the robot did not take the step";
    // The AX-12's alarm shutdown took its torque (Torque Limit 0); the firmware's recovery gives it back.
    resist_[1] = 0;
    idle_for(500);
    EXPECT_EQ(servos_[1]->word(core::ax12::TorqueLimit), 1023);
    EXPECT_TRUE(robot_->joints().ready());
    EXPECT_EQ(std::vector<int16_t>(robot_->learner().rewards(), robot_->learner().rewards() + firmware::kStates * 4),
              before);

    // Walking with a held joint: every faulted move is reported and none is learned.
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 30; ++i) run_one_step();
    const uint32_t steps = robot_->steps();
    const uint16_t faults = robot_->joints().faults();
    resist_[0] = resist_[1] = 3.0;
    idle_for(1500);
    EXPECT_GT(robot_->joints().faults(), faults);
    EXPECT_EQ(robot_->steps(), steps) << "no faulted move counts as a step";
    resist_[0] = resist_[1] = 0;
    for (int i = 0; i < 30; ++i) run_one_step();
    EXPECT_GE(robot_->steps(), steps + 30);
}

TEST_F(Fixture, ALostSyncWriteIsNoticedAndTheGoalsSentAgain) {
    bool damaged = false;
    damage_ = [&](std::vector<uint8_t>& p) {
        if (!damaged && p.size() > 4 && p[4] == static_cast<uint8_t>(dxl::Instruction::SyncWrite)) {
            p.back() ^= 0x5A;  // a wrong checksum: the servos drop it, and nobody answers a broadcast
            damaged = true;
        }
    };
    const size_t from = sent_.size();
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    run_one_step();
    EXPECT_TRUE(damaged);
    EXPECT_EQ(robot_->joints().faults(), 0u);
    // The goal the servo reported was not the one sent: it went again, to that servo alone.
    EXPECT_GE(countSent(from, dxl::Instruction::Write, firmware::kArmServoId) +
                  countSent(from, dxl::Instruction::Write, firmware::kHandServoId),
              1);
}

TEST_F(Fixture, DamagedAnswersAreRetriedWithoutAFault) {
    // Every other answer damaged, five times: each retry gets through (a third bad answer in a row is a fault).
    int damaged = 0, answers = 0;
    damageAnswer_ = [&](std::vector<uint8_t>& answer) {
        if (damaged < 5 && answer.size() > 6 && answers++ % 2 == 0) {
            answer[5] ^= 0x01;
            ++damaged;
        }
    };
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 5; ++i) run_one_step();
    EXPECT_EQ(damaged, 5);
    EXPECT_EQ(robot_->joints().faults(), 0u);
    EXPECT_GE(robot_->joints().bus().retries, 5u);
}

TEST_F(Fixture, TheServoStatusShowsVoltageTemperatureAndLoad) {
    idle_for(600);  // standing: each servo is read every 250 ms
    const Reply r = servoStatus();
    ASSERT_EQ(r.message.servos.count, 2);
    EXPECT_EQ(r.message.servos.layout, proto::kServoStatusLayout);
    for (uint8_t k = 0; k < 2; ++k) {
        const proto::ServoReading s = reading(r, k);
        EXPECT_EQ(s.id, k + 1);
        EXPECT_EQ(s.flags & (proto::ServoAnswering | proto::ServoTorqueOn),
                  proto::ServoAnswering | proto::ServoTorqueOn);
        EXPECT_EQ(s.error, 0);
        EXPECT_NEAR(s.voltage, 111, 2);  // 11.1 V, a little sag under the servos' current
        EXPECT_EQ(s.temperature, 25);    // ambient: nothing has worked hard yet
        EXPECT_NEAR(s.position, k == 0 ? firmware::armGoal(cell_) : firmware::handGoal(cell_), 4);
    }
}

TEST_F(Fixture, ATableReadStillWorksWithTheLargerPayload) {
    const auto replies = exchange(proto::makeReadTable(seq_++, proto::TableId::Rewards, 0, firmware::kStates * 4), 5);
    size_t bytes = 0;
    for (const Reply& r : replies) bytes += r.data.size();
    EXPECT_EQ(bytes, firmware::kStates * 4 * 2u);
    EXPECT_EQ(replies.size(), 2u) << "100 rewards in chunks of 62";
}

}  // namespace

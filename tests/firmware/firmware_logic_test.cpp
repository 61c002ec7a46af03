// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The firmware's logic on the fake HAL (QMK-style fixtures: run_one_step(),
// idle_for(ms)). The fixture plays a crawler whose moves pay the rewards of
// core's kinematic crawler on a 5x5 grid (rounded to encoder counts): it
// watches the servo pulses and adds the move's ticks to the encoder.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/crawler_kinematics.h"
#include "core/protocol/table_transfer.h"
#include "firmware/app/robot.h"
#include "firmware/hal/fake/fake_hal.h"
#include "firmware_test_support.h"

using namespace crawlerlab;
using firmware::Robot;
using firmware_test::encode;
using firmware_test::Reply;
namespace fake = crawlerlab::firmware::fake;
namespace proto = crawlerlab::core::protocol;

namespace {

class FirmwareFixture : public ::testing::Test {
protected:
    void SetUp() override {
        fake::reset();
        core::CrawlerConfig config = core::cs188Crawler();
        config.geometry.rows = firmware::kRows;
        config.geometry.cols = firmware::kCols;
        config.subSteps = 8;
        std::vector<core::Value> r(firmware::kStates * 4);
        core::tabulateCrawlerRewards(config, r.data());
        for (size_t i = 0; i < r.size(); ++i) rewards_[i] = static_cast<int>(std::lround(r[i]));
        boot();
    }

    /** Power-on: a new Robot on the same fake chip (its EEPROM kept). */
    void boot() {
        robot_.reset(new Robot());
        robot_->begin();
        cell_ = cellOfServos();
    }

    int cellOfServos() const {
        const int row = (fake::servoPulse(HAL_SERVO_ARM) - 1000) * (firmware::kRows - 1) / 1000;
        const int col = (fake::servoPulse(HAL_SERVO_HAND) - 1000) * (firmware::kCols - 1) / 1000;
        return row * firmware::kCols + col;
    }

    /** One millisecond: the robot polls, and a move it commanded pays its reward on the encoder. */
    void tick() {
        robot_->poll();
        const int now = cellOfServos();
        if (now != cell_) {
            for (int a = 0; a < 4; ++a)
                if (core::compactNext(core::CompactGrid{firmware::kRows, firmware::kCols}, cell_, a) == now)
                    fake::addEncoderTicks(rewards_[cell_ * 4 + a]);
            cell_ = now;
        }
        fake::advanceMs(1);
    }

    void idle_for(uint32_t ms) {
        for (uint32_t i = 0; i < ms; ++i) tick();
    }

    void run_one_step() {
        const uint32_t before = robot_->steps();
        for (int i = 0; i < 1000 && robot_->steps() == before; ++i) tick();
        ASSERT_NE(robot_->steps(), before) << "no step completed within 1 s";
    }

    std::vector<Reply> exchange(const proto::Message& command, uint32_t ms = 2) {
        const std::vector<uint8_t> bytes = encode(command);
        fake::feedUart(bytes.data(), bytes.size());
        idle_for(ms);
        return received();
    }

    std::vector<Reply> received() {
        std::vector<uint8_t> out(fake::pendingUartOutput());
        out.resize(fake::takeUart(out.data(), out.size()));
        return host_.push(out);
    }

    std::unique_ptr<Robot> robot_;
    firmware_test::ReplyDecoder host_;
    int rewards_[firmware::kStates * 4];
    int cell_ = 0;
    uint8_t seq_ = 1;
};

TEST_F(FirmwareFixture, HelloAnnouncesTheGridTheCapabilitiesAndThePayloadLimit) {
    const auto replies = exchange(proto::makeCommand(proto::MessageType::Hello, seq_));
    ASSERT_EQ(replies.size(), 1u);
    const proto::HelloInfo& h = replies[0].message.hello;
    EXPECT_EQ(replies[0].message.seq, seq_);
    EXPECT_EQ(h.rows, firmware::kRows);
    EXPECT_EQ(h.cols, firmware::kCols);
    // The 5x5 image has the counter rule (CapExploration); a 10x10 ATmega32 image has no RAM for it. Both have
    // the CRC-32 frame check.
    EXPECT_EQ(h.capabilities, firmware::kCounterExploration ? 0xBF : 0x9F);
    EXPECT_EQ(h.maxPayload, 64);
}

TEST_F(FirmwareFixture, WalkingLearnsAGaitThatMovesTheCounterSteadilyForward) {
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 400; ++i) run_one_step();
    const int32_t before = robot_->counter();
    for (int i = 0; i < 100; ++i) run_one_step();
    // The best 5x5 gait gains about 7 counts per step; epsilon = 0.1 costs some of it.
    EXPECT_GT(robot_->counter() - before, 300);
}

TEST_F(FirmwareFixture, TheInvertSwitchMakesItLearnToWalkBackwards) {
    fake::setDipSwitches(HAL_DIP_INVERT_ENCODER);
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 400; ++i) run_one_step();
    const int32_t before = robot_->counter();
    for (int i = 0; i < 100; ++i) run_one_step();
    EXPECT_LT(robot_->counter() - before, -300);
}

TEST_F(FirmwareFixture, StopWalkingFinishesTheMoveAndStops) {
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    run_one_step();
    exchange(proto::makeCommand(proto::MessageType::StopWalking, seq_++));
    idle_for(300);
    const uint32_t steps = robot_->steps();
    idle_for(1000);
    EXPECT_EQ(robot_->steps(), steps);
    EXPECT_FALSE(robot_->moving());
}

TEST_F(FirmwareFixture, RemoteStepReportsTheRewardOnceEvenWhenRetried) {
    const int start = cell_;
    const proto::Message step = proto::makeRemoteStep(seq_++, core::Left);
    auto replies = exchange(step, 50);
    EXPECT_TRUE(replies.empty());  // the answer comes when the move ends
    const std::vector<uint8_t> bytes = encode(step);
    fake::feedUart(bytes.data(), bytes.size());  // the host's retry while moving
    idle_for(200);
    replies = received();
    ASSERT_EQ(replies.size(), 1u);
    const proto::StepReport& r = replies[0].message.step;
    EXPECT_EQ(r.state, start);
    EXPECT_EQ(r.nextState, start - 1);
    EXPECT_EQ(r.reward, rewards_[start * 4 + core::Left]);
    fake::feedUart(bytes.data(), bytes.size());  // a late retry: the cached answer, no second move
    idle_for(200);
    replies = received();
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.step.nextState, start - 1);
    EXPECT_EQ(robot_->state(), start - 1);
}

TEST_F(FirmwareFixture, RemoteStepWhileWalkingIsBusy) {
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    const auto replies = exchange(proto::makeRemoteStep(seq_++, core::Up));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_TRUE(replies[0].message.isNak());
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::Busy));
}

TEST_F(FirmwareFixture, ParametersAreSetAndGammaOneIsRejected) {
    exchange(proto::makeSetGamma(seq_++, 31130));
    exchange(proto::makeSetEpsilon(seq_++, 1000));
    exchange(proto::makeSetAlpha(seq_++, 2000));
    auto replies = exchange(proto::makeSetGamma(seq_++, 0x8000));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::OutOfRange));
    replies = exchange(proto::makeCommand(proto::MessageType::GetStatus, seq_++));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.status.gamma, 31130);
    EXPECT_EQ(replies[0].message.status.epsilon, 1000);
    EXPECT_EQ(replies[0].message.status.alpha, 2000);
}

TEST_F(FirmwareFixture, RewardsWrittenInChunksAreReadBackAndABadChecksumKeepsTheOldTable) {
    std::vector<uint8_t> table(firmware::kStates * 4 * 2);
    for (size_t i = 0; i < table.size() / 2; ++i) proto::writeU16(&table[i * 2], static_cast<uint16_t>(i * 7 - 50));
    proto::TableSender sender(proto::TableId::Rewards, table.data(), 0, firmware::kStates * 4, 64);
    const int16_t before = robot_->learner().rewards()[1];  // 0, or the counter rule's optimism
    auto replies = exchange(proto::makeWriteTableBegin(seq_++, proto::TableId::Rewards, firmware::kStates * 4,
                                                       static_cast<uint16_t>(sender.crc() ^ 1)));
    while (!sender.done()) exchange(sender.next(seq_++, false));
    replies = exchange(proto::makeWriteTableCommit(seq_++, proto::TableId::Rewards));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::ChecksumMismatch));
    EXPECT_EQ(robot_->learner().rewards()[1], before);

    sender.rewind(0);
    exchange(proto::makeWriteTableBegin(seq_++, proto::TableId::Rewards, firmware::kStates * 4, sender.crc()));
    while (!sender.done()) exchange(sender.next(seq_++, false));
    replies = exchange(proto::makeWriteTableCommit(seq_++, proto::TableId::Rewards));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_FALSE(replies[0].message.isNak());

    replies = exchange(proto::makeReadTable(seq_++, proto::TableId::Rewards, 0, firmware::kStates * 4), 5);
    std::vector<uint8_t> read;
    for (const Reply& r : replies) read.insert(read.end(), r.data.begin(), r.data.end());
    EXPECT_EQ(read, table);
    ASSERT_GE(replies.size(), 2u);
    EXPECT_TRUE(replies.front().message.hasMore());
    EXPECT_FALSE(replies.back().message.hasMore());
}

TEST_F(FirmwareFixture, AChunkAfterAGapIsOutOfOrder) {
    exchange(proto::makeWriteTableBegin(seq_++, proto::TableId::Values, firmware::kStates, 0));
    const uint8_t data[8] = {};
    const auto replies = exchange(proto::makeTableChunk(seq_++, false, proto::TableId::Values, 2, 2, data));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::OutOfOrder));
    EXPECT_EQ(replies[0].message.error.detail, 0);
}

TEST_F(FirmwareFixture, SavedTablesSurviveAPowerCycle) {
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 200; ++i) run_one_step();
    exchange(proto::makeCommand(proto::MessageType::StopWalking, seq_++));
    idle_for(300);
    exchange(proto::makeSetEpsilon(seq_++, 1234));
    exchange(proto::makeCommand(proto::MessageType::SaveToEeprom, seq_++));
    const std::vector<int16_t> rewards(robot_->learner().rewards(), robot_->learner().rewards() + firmware::kStates * 4);
    const std::vector<int32_t> values(robot_->learner().values(), robot_->learner().values() + firmware::kStates);
    fake::reset(true);
    boot();
    EXPECT_EQ(std::vector<int16_t>(robot_->learner().rewards(), robot_->learner().rewards() + firmware::kStates * 4),
              rewards);
    for (int s = 0; s < firmware::kStates; ++s)  // V recomputed from R: the converged values again
        EXPECT_NEAR(robot_->learner().values()[s] / 65536.0, values[s] / 65536.0, 1.0 + std::fabs(values[s]) / 65536.0 * 0.05);
    EXPECT_EQ(robot_->learner().parameters().epsilon, 1234);
}

TEST_F(FirmwareFixture, QLearningLearnsFromTheMovesAndKeepsOnlyItsQTable) {
    // Q-learning needs far more moves than Algorithm 1 here (it has no model to plan with, and the zero-sum
    // loop 0 <-> 5 is a trap it leaves only by exploring): this checks that it learns, not how fast.
    exchange(proto::makeSetAlgorithm(seq_++, proto::Algorithm::QLearning));
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    for (int i = 0; i < 1500; ++i) run_one_step();
    EXPECT_GT(robot_->counter(), 0);
    // The largest Q value belongs to a move that pays: the update carried the encoder's reward into the table.
    const int16_t* q = robot_->learner().qTable();
    int best = 0;
    for (int i = 1; i < firmware::kStates * 4; ++i)
        if (q[i] > q[best]) best = i;
    EXPECT_GT(q[best], 0);
    EXPECT_GT(rewards_[best], 0);
    auto replies = exchange(proto::makeReadTable(seq_++, proto::TableId::Rewards, 0, 1));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::Unsupported));
    replies = exchange(proto::makeReadTable(seq_++, proto::TableId::QValues, best, 1));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(static_cast<int32_t>(proto::readU32(replies[0].data.data())),
              q[best] * 1024);  // Q.6 to Q16.16
}

TEST_F(FirmwareFixture, GarbageIsSkippedAndTheNextCommandAnswered) {
    core::Rng rng(99);
    std::vector<uint8_t> garbage(5000);
    for (uint8_t& b : garbage) b = static_cast<uint8_t>(rng.next());
    fake::feedUart(garbage.data(), garbage.size());
    idle_for(500);
    received();
    const auto replies = exchange(proto::makeCommand(proto::MessageType::ReadCounter, 77));
    ASSERT_GE(replies.size(), 1u);
    EXPECT_EQ(replies.back().message.type, proto::MessageType::ReadCounter);
    EXPECT_EQ(replies.back().message.seq, 77);
}

TEST_F(FirmwareFixture, TelemetryReportsEveryStep) {
    exchange(proto::makeSetTelemetry(seq_++, true));
    exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
    received();
    for (int i = 0; i < 5; ++i) run_one_step();
    idle_for(1);
    const auto replies = received();
    int telemetry = 0;
    for (const Reply& r : replies) telemetry += r.message.type == proto::MessageType::Telemetry;
    EXPECT_GE(telemetry, 5);
}

}  // namespace

TEST_F(FirmwareFixture, TheCounterRuleIsTheDefaultAfterPowerUpAndEpsilonGreedyCanBeChosen) {
    if (!firmware::kCounterExploration) GTEST_SKIP() << "this image has no counter rule";
    auto status = [&] {
        const auto replies = exchange(proto::makeCommand(proto::MessageType::GetStatus, seq_++));
        EXPECT_EQ(replies.size(), 1u);
        return replies.empty() ? proto::StatusInfo{} : replies[0].message.status;
    };
    EXPECT_TRUE(status().mode & proto::ModeCounterExploration);
    auto replies = exchange(proto::makeSetExploration(seq_++, proto::Exploration::EpsilonGreedy));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_FALSE(replies[0].message.isNak());
    EXPECT_FALSE(status().mode & proto::ModeCounterExploration);
    EXPECT_EQ(robot_->learner().exploration(), core::CompactRule::EpsilonGreedy);
    EXPECT_EQ(robot_->learner().rewards()[1], 0) << "epsilon-greedy: Algorithm 1's r = 0 for untried pairs";
    replies = exchange(proto::makeSetExploration(seq_++, proto::Exploration::Counter));
    EXPECT_FALSE(replies[0].message.isNak());
    EXPECT_EQ(robot_->learner().rewards()[1], robot_->learner().explorer().optimism()) << "the optimism again";
    // A rule the protocol does not have: a NAK naming the field, the rule unchanged.
    proto::Message bad = proto::makeSetExploration(seq_++, proto::Exploration::Counter);
    bad.exploration = 7;
    replies = exchange(bad);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].message.error.code, static_cast<uint8_t>(proto::ErrorCode::OutOfRange));
    EXPECT_EQ(robot_->learner().exploration(), core::CompactRule::Counter);
    exchange(proto::makeSetExploration(seq_++, proto::Exploration::EpsilonGreedy));
    boot();
    EXPECT_EQ(robot_->learner().exploration(), core::CompactRule::Counter) << "the default after a reset";
}

TEST_F(FirmwareFixture, TheSeedMakesRunsDifferAndTheSameSeedRepeatsARun) {
    auto walk = [&](uint32_t seed) {
        fake::reset();
        boot();
        exchange(proto::makeSetSeed(seq_++, seed));
        exchange(proto::makeCommand(proto::MessageType::StartWalking, seq_++));
        std::vector<int> states;
        for (int i = 0; i < 60; ++i) {
            run_one_step();
            states.push_back(robot_->state());
        }
        return states;
    };
    const std::vector<int> a = walk(7), b = walk(7), c = walk(8);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

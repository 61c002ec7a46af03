// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The lab firmware's logic on the fake HAL with a simulated bus (QMK-style
// fixtures: run_one_step(), idle_for(ms)): two simulated AX-12s
// (firmware/sim/ax12_servo.h) take what the firmware sends on the servo bus
// and answer it, move at their speed, and a move between grid cells pays the
// kinematic carpet crawler's reward on the encoder once both servos stand at
// the new cell. Tests can unplug a servo, hold one, or damage a packet.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "core/crawler_kinematics.h"
#include "core/dynamixel/dynamixel_packet.h"
#include "firmware/app/lab_joint_map.h"
#include "firmware/app/robot.h"
#include "firmware/hal/fake/fake_hal.h"
#include "firmware/sim/ax12_servo.h"
#include "firmware_test_support.h"

namespace lab_test {

using namespace crawlerlab;
namespace fake = crawlerlab::firmware::fake;
namespace proto = crawlerlab::core::protocol;
using firmware_test::Reply;

/** One packet the firmware sent on the bus, and when (ms). */
struct SentPacket {
    std::vector<uint8_t> bytes;
    uint32_t ms;
};

class LabFixture : public ::testing::Test {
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
        servos_[0].reset(new firmware::Ax12Servo(firmware::kArmServoId));
        servos_[1].reset(new firmware::Ax12Servo(firmware::kHandServoId));
        robot_.reset(new firmware::Robot());
        robot_->begin();
        idle_for(100);  // the firmware finds the servos, configures them and moves to the start cell
        cell_ = cellOfServos();
    }

    /** The grid cell both servos stand at (within the firmware's tolerance), or -1 between cells. */
    int cellOfServos() const {
        for (uint16_t s = 0; s < firmware::kStates; ++s)
            if (std::fabs(servos_[0]->position() - firmware::armGoal(s)) <= 4 &&
                std::fabs(servos_[1]->position() - firmware::handGoal(s)) <= 4)
                return s;
        return -1;
    }

    /** One millisecond: the robot polls, the bus carries its packets and the answers, the servos move. */
    void tick() {
        robot_->poll();
        std::vector<uint8_t> out(256);
        out.resize(fake::takeBus(out.data(), out.size()));
        const double now = now_ * 1000.0;
        if (!out.empty()) {
            sent_.push_back({out, now_});
            if (damage_) damage_(out);
        }
        for (size_t i = 0; i < out.size(); ++i)
            for (auto& s : servos_) s->receive(out[i], now + 10.0 * (i + 1));
        for (auto& s : servos_) {
            uint8_t byte;
            double at;
            std::vector<uint8_t> answer;
            while (s->nextByte(now + 1000, byte, at)) answer.push_back(byte);
            if (!answer.empty() && damageAnswer_) damageAnswer_(answer);
            fake::feedBus(answer.data(), answer.size());
        }
        for (int k = 0; k < 2; ++k) servos_[k]->update(0.001, load_[k], resist_[k], servos_[1 - k]->current());
        const int now_cell = cellOfServos();
        if (now_cell >= 0 && now_cell != cell_) {
            for (int a = 0; a < 4; ++a)
                if (core::compactNext(core::CompactGrid{firmware::kRows, firmware::kCols}, cell_, a) == now_cell)
                    fake::addEncoderTicks(rewards_[cell_ * 4 + a]);
            cell_ = now_cell;
        }
        fake::advanceMs(1);
        ++now_;
    }

    void idle_for(uint32_t ms) {
        for (uint32_t i = 0; i < ms; ++i) tick();
    }

    void run_one_step() {
        const uint32_t before = robot_->steps();
        for (int i = 0; i < 2000 && robot_->steps() == before; ++i) tick();
        ASSERT_NE(robot_->steps(), before) << "no step completed within 2 s";
    }

    std::vector<Reply> exchange(const proto::Message& command, uint32_t ms = 2) {
        const std::vector<uint8_t> bytes = firmware_test::encode(command);
        fake::feedUart(bytes.data(), bytes.size());
        idle_for(ms);
        return received();
    }

    std::vector<Reply> received() {
        std::vector<uint8_t> out(fake::pendingUartOutput());
        out.resize(fake::takeUart(out.data(), out.size()));
        return host_.push(out);
    }

    /** The robot's answer to GetServoStatus (its readings in `data`). */
    Reply servoStatus() {
        for (const Reply& r : exchange(proto::makeCommand(proto::MessageType::GetServoStatus, seq_++)))
            if (r.message.type == proto::MessageType::GetServoStatus && r.message.isResponse()) return r;
        ADD_FAILURE() << "no answer to GetServoStatus";
        return Reply{};
    }

    static proto::ServoReading reading(const Reply& r, uint8_t i) {
        proto::ServoStatusInfo s = r.message.servos;
        s.readings = r.data.data();
        return proto::servoReading(s, i);
    }

    /** Packets on the bus since `from` (an index into sent_) whose instruction is `instruction`. */
    int countSent(size_t from, core::dynamixel::Instruction instruction, uint8_t id) const {
        int n = 0;
        for (size_t i = from; i < sent_.size(); ++i) {
            const std::vector<uint8_t>& p = sent_[i].bytes;
            if (p.size() >= 6 && p[2] == id && p[4] == static_cast<uint8_t>(instruction)) ++n;
        }
        return n;
    }

    std::unique_ptr<firmware::Robot> robot_;
    std::unique_ptr<firmware::Ax12Servo> servos_[2];
    double resist_[2] = {0, 0};
    double load_[2] = {0, 0};  ///< N m on each horn, towards higher positions
    std::function<void(std::vector<uint8_t>&)> damage_, damageAnswer_;
    std::vector<SentPacket> sent_;
    firmware_test::ReplyDecoder host_;
    int rewards_[firmware::kStates * 4];
    int cell_ = 0;
    uint32_t now_ = 0;
    uint8_t seq_ = 1;
};

}  // namespace lab_test

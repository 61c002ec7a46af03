// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/servo_joints.h"

#include "core/dynamixel/ax12_control_table.h"
#include "firmware/app/lab_joint_map.h"

namespace crawlerlab {
namespace firmware {

namespace dxl = core::dynamixel;
namespace ax12 = core::ax12;
namespace proto = core::protocol;

namespace {

const uint8_t kIds[ServoJoints::kServos] = {kArmServoId, kHandServoId};
const uint8_t kNone = 0xFF;

// Each poll reads Goal Position (30) to Moving (46): goal, speed, torque limit, position, speed, load, voltage,
// temperature, registered, (45), moving. The goal shows whether the SYNC_WRITE arrived, the torque limit whether
// an alarm shutdown took the torque.
const uint8_t kReadFrom = ax12::GoalPosition;
const uint8_t kReadLength = 17;
static_assert(kReadLength <= kBusMaxAnswerParameters, "the exchange holds the poll's answer");

struct Setting {
    uint8_t address;
    uint8_t length;
    uint8_t data[4];
};

// Written to both servos at once (broadcast, unanswered) at power-up and after every fault.
const Setting kSettings[] = {
    {ax12::StatusReturnLevel, 1, {1, 0, 0, 0}},  // answer PING and READ only: a WRITE costs no bus time back
    {ax12::ReturnDelayTime, 1, {kServoReturnDelay, 0, 0, 0}},
    // Compliance margins as from the factory (1), slopes 4 instead of 32: inside its slope the servo's torque falls
    // off with the distance to the goal, so a slope of 32 units makes the last 10 degrees of every move a slow
    // creep of some 25 ms, 4 units about 7 ms (the crawler is light, and a stiff joint is what it needs).
    {ax12::CwComplianceMargin, 4, {1, 1, 4, 4}},
    {ax12::MovingSpeed, 2, {0, 0}},        // 0: as fast as the servo can
    {ax12::TorqueLimit, 2, {0xFF, 0x03}},  // 1023, which also undoes an alarm shutdown's 0
    {ax12::TorqueEnable, 1, {1, 0, 0, 0}},
};
const uint8_t kSettingCount = sizeof kSettings / sizeof kSettings[0];

const uint8_t kServoErrorBits =
    dxl::ErrorInputVoltage | dxl::ErrorAngleLimit | dxl::ErrorOverheating | dxl::ErrorRange | dxl::ErrorInstruction;

uint16_t distance(uint16_t a, uint16_t b) {
    return a > b ? a - b : b - a;
}

}  // namespace

ServoJoints::ServoJoints()
    : phase_(Phase::Ping),
      step_(0),
      current_(kNone),
      startPending_(false),
      goalResend_(false),
      home_(0),
      target_(0),
      moveStartMs_(0),
      nextPollMs_(0),
      lastFault_{0, 0, 0},
      faults_(0) {
    for (uint8_t k = 0; k < kServos; ++k) {
        goal_[k] = position_[k] = goalRead_[k] = progressPosition_[k] = 0;
        moving_[k] = fresh_[k] = stopped_[k] = false;
        progressMs_[k] = 0;
        const proto::ServoReading r = {kIds[k], 0, 0, 0, 0, 0, 0};
        proto::writeServoReading(readings_ + k * proto::kServoReadingSize, r);
    }
}

void ServoJoints::begin(uint16_t cell, uint32_t now) {
    home_ = target_ = cell;
    phase_ = Phase::Ping;
    step_ = 0;
    nextPollMs_ = now;
}

void ServoJoints::start(uint16_t cell, uint32_t) {
    target_ = cell;
    startPending_ = true;  // sent by poll() as soon as the bus is free
}

void ServoJoints::status(proto::ServoStatusInfo& out) const {
    const BusCounters& b = exchange_.counters();
    out = proto::ServoStatusInfo{proto::kServoStatusLayout, kServos,          faults_,          b.timeouts, b.retries,
                                 lastFault_.kind,           lastFault_.servo, lastFault_.error, readings_};
}

void ServoJoints::beginMove(uint16_t cell, uint32_t now) {
    target_ = cell;
    goal_[0] = armGoal(cell);
    goal_[1] = handGoal(cell);
    uint8_t data[kServos * 2];
    for (uint8_t k = 0; k < kServos; ++k) {
        dxl::putWord(data + 2 * k, goal_[k]);
        fresh_[k] = false;
        progressPosition_[k] = position_[k];
        progressMs_[k] = now;
    }
    uint8_t packet[HAL_BUS_MAX_PACKET];
    const size_t n = dxl::writeSyncWrite(packet, sizeof packet, ax12::GoalPosition, 2, kIds, data, kServos);
    current_ = kNone;
    exchange_.start(packet, static_cast<uint8_t>(n), dxl::kBroadcastId, now);
    moveStartMs_ = now;
    nextPollMs_ = now;
    step_ = 0;
}

void ServoJoints::nextExchange(uint32_t now) {
    if (phase_ == Phase::Ready && startPending_) {
        startPending_ = false;
        phase_ = Phase::Moving;
        beginMove(target_, now);
        return;
    }
    uint8_t packet[HAL_BUS_MAX_PACKET];
    size_t n = 0;
    uint8_t answerFrom = dxl::kBroadcastId;
    switch (phase_) {
    case Phase::Ping:
        if (static_cast<int32_t>(now - nextPollMs_) < 0) return;
        n = dxl::writePing(packet, sizeof packet, kIds[step_]);
        answerFrom = kIds[step_];
        current_ = step_;
        break;
    case Phase::Configure: {
        const Setting& s = kSettings[step_];
        n = dxl::writeWrite(packet, sizeof packet, dxl::kBroadcastId, s.address, s.data, s.length);
        current_ = kNone;
        break;
    }
    case Phase::Ready:  // standing: a servo is read now and then
    case Phase::Homing:
    case Phase::Moving:
        if (goalResend_) {
            // The SYNC_WRITE did not reach this servo (or it restarted): its goal again, on its own.
            goalResend_ = false;
            const uint8_t k = step_ == 0 ? kServos - 1 : static_cast<uint8_t>(step_ - 1);
            uint8_t data[2];
            dxl::putWord(data, goal_[k]);
            n = dxl::writeWrite(packet, sizeof packet, kIds[k], ax12::GoalPosition, data, 2);
            current_ = kNone;
            break;
        }
        if (static_cast<int32_t>(now - nextPollMs_) < 0) return;
        n = dxl::writeRead(packet, sizeof packet, kIds[step_], kReadFrom, kReadLength);
        answerFrom = kIds[step_];
        current_ = step_;
        break;
    }
    exchange_.start(packet, static_cast<uint8_t>(n), answerFrom, now);
}

MoveProgress ServoJoints::fault(uint8_t kind, uint8_t k, uint8_t error, uint32_t now) {
    lastFault_ = JointFault{kind, kIds[k], error};
    ++faults_;
    phase_ = Phase::Ping;
    step_ = 0;
    startPending_ = false;
    goalResend_ = false;
    nextPollMs_ = now + kServoRecoverMs;
    return MoveProgress::Fault;
}

bool ServoJoints::arrived(uint8_t k) const {
    // Stopped: MOVING = 0, or no speed at all. A loaded AX-12 stops a unit or two short of its goal, inside its
    // compliance slope where its torque no longer beats the load, and keeps MOVING = 1 there.
    return fresh_[k] && (!moving_[k] || stopped_[k]) && goalRead_[k] == goal_[k] &&
           distance(position_[k], goal_[k]) <= kServoGoalTolerance;
}

bool ServoJoints::takeReading(uint8_t k, uint32_t) {
    const uint8_t* a = exchange_.answer();
    const uint8_t error = exchange_.answerError();
    if (exchange_.answerLength() != kReadLength) return false;
    goalRead_[k] = dxl::word(a);
    const uint16_t torqueLimit = dxl::word(a + 4);
    position_[k] = dxl::word(a + 6);
    stopped_[k] = (dxl::word(a + 8) & 0x3FF) == 0;
    moving_[k] = a[16] != 0;
    fresh_[k] = true;
    const proto::ServoReading r = {
        kIds[k],
        error,
        static_cast<uint8_t>(proto::ServoAnswering | (torqueLimit != 0 ? proto::ServoTorqueOn : 0) |
                             (moving_[k] ? proto::ServoMoving : 0)),
        position_[k],
        ax12::signedLoad(dxl::word(a + 10)),
        a[12],
        a[13]};
    proto::writeServoReading(readings_ + k * proto::kServoReadingSize, r);
    return true;
}

MoveProgress ServoJoints::afterExchange(BusExchange::State state, uint32_t now) {
    const uint8_t k = current_;
    current_ = kNone;
    if (phase_ == Phase::Configure) {
        if (++step_ == kSettingCount) {
            phase_ = Phase::Homing;
            beginMove(home_, now);
        }
        return MoveProgress::Moving;
    }
    if (k == kNone) return MoveProgress::Moving;  // a SYNC_WRITE or a goal sent again: nothing comes back
    uint8_t* reading = readings_ + k * proto::kServoReadingSize;
    if (state == BusExchange::State::Failed) {
        reading[2] = 0;  // flags: not answering
        if (phase_ == Phase::Ping) {
            // Recovering: keep asking, the fault has been reported.
            step_ = 0;
            nextPollMs_ = now + kServoRecoverMs;
            return MoveProgress::Moving;
        }
        return fault(static_cast<uint8_t>(proto::ServoFaultKind::NoAnswer), k, 0, now);
    }
    if (phase_ == Phase::Ping) {
        reading[2] |= proto::ServoAnswering;
        if (++step_ == kServos) {
            phase_ = Phase::Configure;
            step_ = 0;
        }
        return MoveProgress::Moving;
    }
    const uint8_t error = exchange_.answerError();
    if (!takeReading(k, now)) return fault(static_cast<uint8_t>(proto::ServoFaultKind::ServoError), k, error, now);
    if ((error & dxl::ErrorOverload) != 0 || (reading[2] & proto::ServoTorqueOn) == 0)
        return fault(static_cast<uint8_t>(proto::ServoFaultKind::Overload), k, error, now);
    if ((error & kServoErrorBits) != 0)
        return fault(static_cast<uint8_t>(proto::ServoFaultKind::ServoError), k, error, now);

    step_ = static_cast<uint8_t>((k + 1) % kServos);
    if (phase_ == Phase::Ready) {
        nextPollMs_ = now + kServoIdlePollMs / kServos;
        return MoveProgress::Moving;
    }
    if (step_ == 0) nextPollMs_ = now + kServoPollMs;
    if (goalRead_[k] != goal_[k]) goalResend_ = true;
    if (arrived(0) && arrived(1)) {
        const bool learned = phase_ == Phase::Moving;
        phase_ = Phase::Ready;
        home_ = target_;
        nextPollMs_ = now + kServoIdlePollMs;
        return learned ? MoveProgress::Done : MoveProgress::Moving;
    }
    if (!arrived(k)) {
        if (distance(position_[k], progressPosition_[k]) >= kServoProgressUnits) {
            progressPosition_[k] = position_[k];
            progressMs_[k] = now;
        } else if (now - progressMs_[k] >= kServoStallMs) {
            return fault(static_cast<uint8_t>(proto::ServoFaultKind::Stalled), k, error, now);
        }
    }
    if (now - moveStartMs_ >= kServoMoveTimeoutMs)
        return fault(static_cast<uint8_t>(proto::ServoFaultKind::Stalled), k, error, now);
    return MoveProgress::Moving;
}

MoveProgress ServoJoints::poll(uint32_t now) {
    const BusExchange::State state = exchange_.poll(now);
    if (state == BusExchange::State::Answered || state == BusExchange::State::Failed) {
        exchange_.finish();
        const MoveProgress progress = afterExchange(state, now);
        if (progress != MoveProgress::Moving) return progress;
    }
    if (exchange_.idle()) nextExchange(now);
    return MoveProgress::Moving;
}

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/robot.h"

#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace proto = core::protocol;

namespace {

const core::CompactGrid kGrid = {kRows, kCols};

uint16_t pulseFor(uint8_t index, uint8_t buckets) {
    // Bucket 0 at 1.0 ms, the last at 2.0 ms: the servo's full travel split evenly.
    const uint16_t span = HAL_SERVO_MAX_US - HAL_SERVO_MIN_US;
    return static_cast<uint16_t>(HAL_SERVO_MIN_US + (static_cast<uint32_t>(span) * index) / (buckets - 1));
}

int16_t saturate16(int32_t v) {
    return static_cast<int16_t>(v > core::kInt16Max ? core::kInt16Max : v < core::kInt16Min ? core::kInt16Min : v);
}

}  // namespace

Robot::Robot()
    : rng_(kRandomSeed),
      state_(startCell()),
      moveNext_(startCell()),
      moveAction_(0),
      walking_(false),
      moving_(false),
      remoteMove_(false),
      telemetry_(false),
      settled_(false),
      bootMs_(0),
      moveStartMs_(0),
      moveStartTicks_(0),
      counterBase_(0),
      steps_(0),
      telemetrySeq_(0),
      remoteCommand_(),
      decoder_(body_, sizeof body_),
      duplicates_(cache_, sizeof cache_) {}

uint16_t Robot::armPulse(uint16_t cell) { return pulseFor(static_cast<uint8_t>(cell / kCols), kRows); }
uint16_t Robot::handPulse(uint16_t cell) { return pulseFor(static_cast<uint8_t>(cell % kCols), kCols); }

void Robot::begin() {
    const uint8_t switches = hal_dip_switches();
    if (!(switches & HAL_DIP_RESET_LEARNING)) learner_.load();
    counterBase_ = hal_encoder_count();
    moveServos(state_);
    bootMs_ = hal_millis();
    walking_ = (switches & HAL_DIP_AUTOSTART) != 0;
}

int32_t Robot::counter() const { return hal_encoder_count() - counterBase_; }

void Robot::moveServos(uint16_t cell) {
    hal_servo_set(HAL_SERVO_ARM, armPulse(cell));
    hal_servo_set(HAL_SERVO_HAND, handPulse(cell));
}

bool Robot::poll() {
    bool busy = pollLink();
    const uint32_t now = hal_millis();
    if (moving_) {
        if (now - moveStartMs_ >= kMoveMs) {
            finishMove(now);
            busy = true;
        }
    } else if (walking_) {
        // Not before the servos can have reached the start cell: a first move from anywhere else would pay a
        // wrong reward (and a host has the time to set a seed before the first action).
        if (!settled_) settled_ = now - bootMs_ >= kMoveMs;
        if (settled_) {
            startMove(learner_.act(state_, rng_));  // lines 5-10 of Algorithm 1
            busy = true;
        }
    }
    return busy;
}

void Robot::startMove(int action) {
    const int16_t next = core::compactNext(kGrid, state_, action);
    moveAction_ = static_cast<uint8_t>(action);
    moveNext_ = next == core::kCompactNoState ? state_ : static_cast<uint16_t>(next);  // a blocked remote move
    moveStartTicks_ = hal_encoder_count();
    moveStartMs_ = hal_millis();
    moving_ = true;
    moveServos(moveNext_);  // line 11: a_t executed
}

void Robot::finishMove(uint32_t) {
    // The reward is what the encoder counted over the move; switch 1 inverts it, so the robot learns to walk
    // backwards while the distance counter c keeps counting the wheel as it turns.
    const int32_t ticks = hal_encoder_count() - moveStartTicks_;
    const bool invert = (hal_dip_switches() & HAL_DIP_INVERT_ENCODER) != 0;
    const int16_t reward = saturate16(invert ? -ticks : ticks);
    moving_ = false;
    proto::StepReport report = {steps_, state_, moveAction_, moveNext_, reward, counter()};
    if (remoteMove_) {
        // Remote steps are the host's experiment: the robot executes and reports, but does not learn.
        remoteMove_ = false;
        state_ = moveNext_;
        reply(remoteCommand_, proto::makeStepReply(remoteCommand_.header.seq, report));
        return;
    }
    learner_.learn(state_, moveAction_, reward, moveNext_);  // lines 12-16
    state_ = moveNext_;
    ++steps_;
    if (telemetry_) send(proto::makeTelemetry(telemetrySeq_++, report));
}

}  // namespace firmware
}  // namespace crawlerlab

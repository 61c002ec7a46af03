// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/robot.h"

#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace proto = core::protocol;

namespace {

const core::CompactGrid kGrid = {kRows, kCols};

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
#if CRAWLER_LAB_BOARD
      exploreNext_(false),
      faultSeq_(0),
#endif
      moveStartTicks_(0),
      counterBase_(0),
      steps_(0),
      telemetrySeq_(0),
      remoteCommand_(),
      decoder_(body_, sizeof body_),
      duplicates_(cache_, sizeof cache_) {}

void Robot::begin() {
    const uint8_t switches = hal_dip_switches();
    if (!(switches & HAL_DIP_RESET_LEARNING)) learner_.load();
    counterBase_ = hal_encoder_count();
    joints_.begin(state_, hal_millis());
    walking_ = (switches & HAL_DIP_AUTOSTART) != 0;
}

int32_t Robot::counter() const { return hal_encoder_count() - counterBase_; }

bool Robot::poll() {
    bool busy = pollLink();
    const uint32_t now = hal_millis();
    const MoveProgress progress = joints_.poll(now);
    if (progress == MoveProgress::Fault) {
        onFault();
        busy = true;
    } else if (moving_) {
        if (progress == MoveProgress::Done) {
            finishMove(now);
            busy = true;
        }
    } else if (walking_ && joints_.ready() && joints_.settled()) {
        startMove(nextAction());  // lines 5-10 of Algorithm 1
        busy = true;
    }
    return busy;
}

int Robot::nextAction() {
#if CRAWLER_LAB_BOARD
    if (exploreNext_) {
        // After a fault a uniformly random available action, as an exploration step of epsilon-greedy would take.
        exploreNext_ = false;
        return rng_.pickAction(core::compactAvailable(kGrid, state_));
    }
#endif
    return learner_.act(state_, rng_);
}

void Robot::startMove(int action) {
    const int16_t next = core::compactNext(kGrid, state_, action);
    moveAction_ = static_cast<uint8_t>(action);
    moveNext_ = next == core::kCompactNoState ? state_ : static_cast<uint16_t>(next);  // a blocked remote move
    moveStartTicks_ = hal_encoder_count();
    moving_ = true;
    joints_.start(moveNext_, hal_millis());  // line 11: a_t executed
}

void Robot::onFault() {
#if CRAWLER_LAB_BOARD
    // The joints recover on their own (firmware/app/servo_joints.h) and go back to the cell of state_; the move
    // is not learned from: what the encoder counted while a servo failed is not the action's reward.
    exploreNext_ = true;
    const JointFault& f = joints_.lastFault();
    if (moving_) {
        moving_ = false;
        if (remoteMove_) {
            remoteMove_ = false;
            reply(remoteCommand_, proto::makeNak(proto::MessageType::RemoteStep, remoteCommand_.header.seq,
                                                 proto::ErrorCode::ServoFault,
                                                 static_cast<uint16_t>((f.kind << 8) | f.servo)));
        }
    }
    if (telemetry_) {
        proto::ServoStatusInfo status;
        joints_.status(status);
        send(proto::makeServoFaultReport(faultSeq_++, status));
    }
#endif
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

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The laboratory crawler's joints: two AX-12s on the servo bus (arm ID 1,
// hand ID 2). A move sends both goal positions in one SYNC_WRITE, so both
// servos start together, then reads both servos every few milliseconds until
// each reports MOVING = 0 at its goal: the move takes as long as the servos
// need, not a fixed time (stopped: MOVING = 0 or Present Speed 0). A servo that does not answer, reports an error bit
// or stops short of its goal ends the move as a fault; the joints then wait
// for both servos to answer a PING, configure them again (which also restores
// the torque an alarm shutdown took) and move back to the last cell reached.
#include "core/protocol/messages.h"
#include "firmware/app/bus_exchange.h"
#include "firmware/app/move_progress.h"

namespace crawlerlab {
namespace firmware {

/** Read every kServoPollMs while moving; every kServoIdlePollMs one servo while standing. */
const uint8_t kServoPollMs = 4;
const uint16_t kServoIdlePollMs = 250;
/** A servo that has not moved kServoProgressUnits for kServoStallMs, short of its goal, has stalled. */
const uint16_t kServoStallMs = 200;
const uint8_t kServoProgressUnits = 2;
/** A move that lasts longer has failed, whatever the servos say. */
const uint16_t kServoMoveTimeoutMs = 1500;
/** Arrived: within this many position units (0.29 degrees each) of the goal and stopped. */
const uint8_t kServoGoalTolerance = 4;
/** After a fault, the servos are asked again this often until both answer. */
const uint16_t kServoRecoverMs = 100;
/** Return Delay Time written to the servos, in 2 us units: 10 us, well after the HAL has turned the buffer. */
const uint8_t kServoReturnDelay = 5;

struct JointFault {
    uint8_t kind;   ///< core::protocol::ServoFaultKind
    uint8_t servo;  ///< the servo's ID
    uint8_t error;  ///< its status error byte
};

class ServoJoints {
public:
    static const uint8_t kServos = 2;

    ServoJoints();

    void begin(uint16_t cell, uint32_t now);
    void start(uint16_t cell, uint32_t now);
    MoveProgress poll(uint32_t now);
    /** Configured, at rest and not recovering from a fault. */
    bool ready() const { return phase_ == Phase::Ready && !startPending_; }
    /** At the start cell after power-up: ready() already waits for the servos to get there. */
    bool settled() const { return true; }

    const JointFault& lastFault() const { return lastFault_; }
    uint16_t faults() const { return faults_; }
    const BusCounters& bus() const { return exchange_.counters(); }
    /** Bus counters, the last fault and both servos as last read, for GetServoStatus. */
    void status(core::protocol::ServoStatusInfo& out) const;

private:
    enum class Phase : uint8_t { Ping, Configure, Homing, Ready, Moving };

    void beginMove(uint16_t cell, uint32_t now);
    void nextExchange(uint32_t now);
    MoveProgress afterExchange(BusExchange::State state, uint32_t now);
    /** Takes a READ answer of servo `k`; false (and a fault recorded) when it reports one. */
    bool takeReading(uint8_t k, uint32_t now);
    bool arrived(uint8_t k) const;
    MoveProgress fault(uint8_t kind, uint8_t k, uint8_t error, uint32_t now);

    BusExchange exchange_;
    Phase phase_;
    uint8_t step_;       ///< which servo (Ping, the polls) or which setting (Configure) comes next
    uint8_t current_;    ///< what the exchange in flight is: a servo's index, or kNone
    bool startPending_;  ///< a move's SYNC_WRITE waits for the exchange in flight
    bool goalResend_;    ///< the exchange in flight re-sends a servo's goal
    uint16_t home_;      ///< the last cell a move completed at
    uint16_t target_;    ///< the cell of the move under way
    uint32_t moveStartMs_, nextPollMs_;
    uint16_t goal_[kServos];
    uint16_t position_[kServos];
    uint16_t goalRead_[kServos];
    bool moving_[kServos];
    bool stopped_[kServos];  ///< Present Speed 0
    bool fresh_[kServos];    ///< read since the move started
    uint16_t progressPosition_[kServos];
    uint32_t progressMs_[kServos];
    uint8_t readings_[kServos * core::protocol::kServoReadingSize];
    JointFault lastFault_;
    uint16_t faults_;
};

}  // namespace firmware
}  // namespace crawlerlab

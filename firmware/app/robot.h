// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The paper's main loop as a state machine that never blocks on a move:
// choose an action, move the servos, wait for the move while serving the
// serial link, count the encoder ticks over the move as the reward, learn
// (store R, one value-iteration sweep), repeat. poll() is one pass; the AVR's
// main() calls it forever, host tests call it from their fixtures. The joints
// are the board's (firmware/app/joints.h): on the lab board a move can end in
// a servo fault, which is reported and not learned from.
#include "core/protocol/duplicate_filter.h"
#include "core/protocol/frame_decoder.h"
#include "firmware/app/joints.h"
#include "firmware/app/learner.h"
#include "firmware/app/table_writer.h"

namespace crawlerlab {
namespace firmware {

/**
 * Where the robot's own tables are, for the virtual crawler's report (firmware/sim reads the symbol
 * `crawler_probe` in simulated RAM after every move): the Learner's tables (R: states * 4 int16, then V: states
 * int32; or Q: states * 4 int16 under Q-learning), its LearnerParameters and the step count (uint32).
 * On the ATmega32 these are three 16-bit addresses, 6 bytes of RAM.
 */
struct RobotProbe {
    const void* tables;
    const LearnerParameters* parameters;
    const uint32_t* steps;
};

class Robot {
public:
    Robot();

    /** After hal_init(): restores the EEPROM's tables, puts the joints at the start cell, reads the switches. */
    void begin();

    /** One pass of the main loop; false when there was nothing to do (the caller may sleep). */
    bool poll();

    bool walking() const { return walking_; }
    bool moving() const { return moving_; }
    uint16_t state() const { return state_; }
    uint32_t steps() const { return steps_; }
    /** The distance counter c: encoder ticks since the last ResetCounter (negative when walking backwards). */
    int32_t counter() const;
    const Learner& learner() const { return learner_; }
    RobotProbe probe() const { return RobotProbe{learner_.tables(), &learner_.parameters(), &steps_}; }
    const Joints& joints() const { return joints_; }
    const core::protocol::LinkCounters& linkCounters() const { return decoder_.counters(); }

    static uint16_t startCell() { return (kRows / 2) * kCols + kCols / 2; }

private:
    void startMove(int action);
    void finishMove(uint32_t now);
    void onFault();
    int nextAction();

    // The link (robot_link.cpp).
    bool pollLink();
    void handleFrame(const core::protocol::FrameView& frame);
    void execute(const core::protocol::FrameView& frame, const core::protocol::Message& command);
    void readTable(const core::protocol::Message& command);
    void reply(const core::protocol::FrameView& command, const core::protocol::Message& response);
    void acknowledge(const core::protocol::FrameView& command, const core::protocol::Message& m);
    void nak(const core::protocol::FrameView& command, core::protocol::ErrorCode code, uint16_t detail = 0);
    size_t send(const core::protocol::Message& message);

    Learner learner_;
    TableWriter writer_;
    Joints joints_;
    core::Rng rng_;

    uint16_t state_;
    uint16_t moveNext_;
    uint8_t moveAction_;
    bool walking_, moving_, remoteMove_, telemetry_;
#if CRAWLER_LAB_BOARD
    bool exploreNext_;  ///< the move after a fault is a random one: a move that always stalls must not trap it
    uint8_t faultSeq_;  ///< the robot's count of fault reports, their sequence number
#endif
    int32_t moveStartTicks_;
    int32_t counterBase_;
    uint32_t steps_;
    uint8_t telemetrySeq_;
    /** The RemoteStep being executed: its retries are ignored until the move ends and the answer is sent. */
    core::protocol::FrameView remoteCommand_;

    uint8_t body_[core::protocol::bodySizeFor(kLinkPayload)];
    uint8_t frame_[core::protocol::wireSizeFor(kLinkPayload)];
    uint8_t cache_[core::protocol::wireSizeFor(kLinkPayload)];
    core::protocol::FrameDecoder decoder_;
    core::protocol::DuplicateFilter duplicates_;
};

}  // namespace firmware
}  // namespace crawlerlab

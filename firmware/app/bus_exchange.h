// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// One exchange on the lab board's servo bus at a time: an instruction packet
// out and, when it is addressed to one servo and that servo answers it, its
// status packet back; lost or damaged answers are retried. Non-blocking, so
// the radio link is served while a servo answers.
#include "core/dynamixel/dynamixel_parser.h"
#include "firmware/hal/servo_bus.h"

namespace crawlerlab {
namespace firmware {

/** How long an answer may take: a 17-byte read answers within 0.25 ms at 1 Mbps; 2 ticks are 1 to 2 ms. */
const uint8_t kBusAnswerTimeoutMs = 2;
/** Sends after the first, for an answer that did not come or came damaged. */
const uint8_t kBusRetries = 2;
/** The longest status packet the lab firmware reads: 17 bytes of the control table. */
const uint8_t kBusMaxAnswerParameters = 17;

struct BusCounters {
    uint32_t bytesSent;
    uint32_t bytesReceived;
    uint16_t exchanges;
    uint16_t timeouts;  ///< exchanges that failed after every retry
    uint16_t retries;
};

class BusExchange {
public:
    enum class State : uint8_t {
        Idle,      ///< nothing started, or the result was taken
        Busy,      ///< sending, or waiting for the answer
        Answered,  ///< the servo's status packet came (or, for an unanswered instruction, it was sent)
        Failed     ///< no good answer after every retry
    };

    BusExchange();

    /**
     * Starts an exchange. With `answerFrom` a servo's ID, the exchange waits for that servo's status packet;
     * with core::dynamixel::kBroadcastId it is complete once the packet has been sent.
     */
    void start(const uint8_t* packet, uint8_t length, uint8_t answerFrom, uint32_t now);

    State poll(uint32_t now);
    /** Back to Idle once the caller has used the answer. */
    void finish() { state_ = State::Idle; }
    bool idle() const { return state_ == State::Idle; }

    uint8_t answerError() const { return answerError_; }
    const uint8_t* answer() const { return answer_; }
    uint8_t answerLength() const { return answerLength_; }

    const BusCounters& counters() const { return counters_; }

private:
    void send(uint32_t now);
    void attemptFailed(uint32_t now);

    uint8_t packet_[HAL_BUS_MAX_PACKET];
    uint8_t length_;
    uint8_t answerFrom_;
    uint8_t attempts_;
    bool sent_;  ///< the packet is out (hal_bus_send took it); then the answer is awaited
    uint32_t sentMs_;
    State state_;
    uint8_t window_[core::dynamixel::parserWindowFor(kBusMaxAnswerParameters)];
    core::dynamixel::PacketParser parser_;
    uint8_t answer_[kBusMaxAnswerParameters];
    uint8_t answerLength_;
    uint8_t answerError_;
    BusCounters counters_;
};

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/bus_exchange.h"

namespace crawlerlab {
namespace firmware {

namespace dxl = core::dynamixel;

BusExchange::BusExchange()
    : length_(0),
      answerFrom_(dxl::kBroadcastId),
      attempts_(0),
      sent_(false),
      sentMs_(0),
      state_(State::Idle),
      parser_(window_, sizeof window_),
      answerLength_(0),
      answerError_(0),
      counters_{0, 0, 0, 0, 0} {}

void BusExchange::start(const uint8_t* packet, uint8_t length, uint8_t answerFrom, uint32_t now) {
    if (length > sizeof packet_) length = sizeof packet_;  // the builders never make one; hal_bus_send refuses it
    for (uint8_t i = 0; i < length; ++i) packet_[i] = packet[i];
    length_ = length;
    answerFrom_ = answerFrom;
    attempts_ = 0;
    answerLength_ = 0;
    answerError_ = 0;
    state_ = State::Busy;
    ++counters_.exchanges;
    send(now);
}

void BusExchange::send(uint32_t now) {
    // Whatever arrived before this packet is not its answer.
    hal_bus_discard_input();
    parser_.reset();
    sent_ = hal_bus_send(packet_, length_);
    if (sent_) {
        ++attempts_;
        counters_.bytesSent += length_;
    }
    sentMs_ = now;
}

void BusExchange::attemptFailed(uint32_t now) {
    if (attempts_ > kBusRetries) {
        ++counters_.timeouts;
        state_ = State::Failed;
        return;
    }
    ++counters_.retries;
    send(now);
}

BusExchange::State BusExchange::poll(uint32_t now) {
    if (state_ != State::Busy) return state_;
    if (!sent_) {
        send(now);  // the bus was still busy with an earlier packet
        return state_;
    }
    if (hal_bus_sending()) {
        sentMs_ = now;  // the answer's time runs from the end of the packet
        return state_;
    }
    if (answerFrom_ == dxl::kBroadcastId) {
        state_ = State::Answered;
        return state_;
    }
    uint8_t byte;
    while (hal_bus_read(&byte)) {
        ++counters_.bytesReceived;
        parser_.push(byte);
        dxl::Packet p;
        dxl::ParseEvent event;
        while ((event = parser_.take(p)) != dxl::ParseEvent::None) {
            if (event != dxl::ParseEvent::Packet || p.id != answerFrom_) continue;  // damaged, or not the answer
            // A servo that saw our instruction damaged says so instead of answering it: send it again.
            if ((p.code & dxl::ErrorChecksum) != 0 || p.count > sizeof answer_) {
                attemptFailed(now);
                return state_;
            }
            for (uint8_t i = 0; i < p.count; ++i) answer_[i] = p.parameters[i];
            answerLength_ = p.count;
            answerError_ = p.code;
            state_ = State::Answered;
            return state_;
        }
    }
    if (now - sentMs_ >= kBusAnswerTimeoutMs) attemptFailed(now);
    return state_;
}

}  // namespace firmware
}  // namespace crawlerlab

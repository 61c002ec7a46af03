// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/dynamixel/dynamixel_parser.h"

namespace crawlerlab {
namespace core {
namespace dynamixel {

PacketParser::PacketParser(uint8_t* window, uint16_t capacity)
    : window_(window), capacity_(capacity), size_(0), consumed_(0), counters_{0, 0, 0, 0} {}

void PacketParser::reset() {
    size_ = 0;
    consumed_ = 0;
}

void PacketParser::drop(uint16_t n) {
    for (uint16_t i = n; i < size_; ++i) window_[i - n] = window_[i];
    size_ -= n;
}

void PacketParser::push(uint8_t byte) {
    if (consumed_ != 0) {
        drop(consumed_);
        consumed_ = 0;
    }
    // The window holds one candidate at most (take() shortens it), so it is only full when take() was skipped.
    if (size_ == capacity_) {
        drop(1);
        ++counters_.skippedBytes;
    }
    window_[size_++] = byte;
}

ParseEvent PacketParser::take(Packet& out) {
    if (consumed_ != 0) {
        drop(consumed_);
        consumed_ = 0;
    }
    for (;;) {
        uint16_t skip = 0;
        while (skip < size_ && window_[skip] != kHeaderByte) ++skip;
        if (skip != 0) {
            drop(skip);
            counters_.skippedBytes += skip;
        }
        if (size_ < 2) return ParseEvent::None;
        if (window_[1] != kHeaderByte) {
            drop(1);
            ++counters_.skippedBytes;
            continue;
        }
        // An ID is never 0xFF: more 0xFFs belong to the header. Keeping two of them changes nothing, since a
        // candidate at any of them would reach the same ID.
        if (size_ >= 3 && window_[2] == kHeaderByte) {
            drop(1);
            ++counters_.skippedBytes;
            continue;
        }
        if (size_ < 4) return ParseEvent::None;
        const uint8_t id = window_[2];
        const uint8_t length = window_[3];
        const uint16_t total = static_cast<uint16_t>(length + 4);
        if (length < 2 || total > capacity_) {
            ++counters_.badLengths;
            drop(1);
            continue;
        }
        if (size_ < total) return ParseEvent::None;
        const uint8_t count = static_cast<uint8_t>(length - 2);
        out = Packet{id, window_[4], window_ + 5, count};
        if (checksum(id, length, window_[4], window_ + 5, count) == window_[total - 1]) {
            ++counters_.packets;
            consumed_ = total;
            return ParseEvent::Packet;
        }
        // Not a packet: whatever followed its first 0xFF is scanned again at the next take().
        ++counters_.badChecksums;
        consumed_ = 1;
        return ParseEvent::BadChecksum;
    }
}

}  // namespace dynamixel
}  // namespace core
}  // namespace crawlerlab

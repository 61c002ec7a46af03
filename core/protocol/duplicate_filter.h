// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's half of "exactly once": when the host retries a command
// because the response was lost, the robot must answer again without doing
// the work again (a remote step would move twice, a reset would lose the
// distance walked since). It keeps the last command's identity and response.
#include "core/protocol/wire.h"

namespace crawlerlab {
namespace core {
namespace protocol {

/**
 * Remembers the last executed command (sequence number, type and CRC, which together identify a retry:
 * the host re-sends the very same bytes) and a copy of its encoded response in a caller-owned buffer
 * (kMaxWireSize bytes hold any single-frame response).
 */
class DuplicateFilter {
public:
    DuplicateFilter(uint8_t* cache, size_t capacity) : cache_(cache), capacity_(capacity) { forget(); }

    /** True if `command` is a retry of the last remembered command; re-send response() instead of executing. */
    bool isRetry(const FrameView& command) const {
        return valid_ && command.header.seq == seq_ && command.header.type == type_ && command.crc == crc_;
    }

    /**
     * Records an executed command and copies its encoded response. A response too large for the cache
     * (and ReadTable's multi-frame answer, which the robot simply re-reads) is recorded by forget() instead.
     */
    void remember(const FrameView& command, const uint8_t* response, size_t length);

    /** Nothing is a retry any more. Hello calls this: a new session must never match an old command. */
    void forget() {
        valid_ = false;
        length_ = 0;
    }

    const uint8_t* response() const { return cache_; }
    size_t responseLength() const { return length_; }

    /** Retries answered from the cache, for the robot's statistics. */
    uint32_t retriesAnswered() const { return retries_; }
    void countRetry() { ++retries_; }

private:
    uint8_t* cache_;
    size_t capacity_;
    size_t length_ = 0;
    uint32_t retries_ = 0;
    uint16_t crc_ = 0;
    uint8_t seq_ = 0;
    uint8_t type_ = 0;
    bool valid_ = false;
};

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The receiving half of the framing: COBS is undone byte by byte as an
// interrupt-fed ring buffer delivers the bytes, so a frame needs only its
// own body buffer, and every 0x00 on the line is a fresh start.
#include "core/protocol/wire.h"

namespace crawlerlab {
namespace core {
namespace protocol {

/** What the link lost, for the statistics both ends show. */
struct LinkCounters {
    uint32_t framesGood;
    uint32_t badCobs;   ///< a block ran past the delimiter (a lost or inserted byte)
    uint32_t tooShort;  ///< fewer bytes than header + length + check
    uint32_t tooLong;   ///< no delimiter within kMaxBodySize bytes (garbage, or a lost delimiter)
    uint32_t badCrc;
    uint32_t badLength;  ///< the length byte disagrees with the frame's size (good CRC)
    uint32_t badHeader;  ///< a wrong version or reserved flags (good CRC)
};

/**
 * Streaming COBS + CRC decoder; it checks frames with the CRC-16 until setCheck() says otherwise. `push()` takes one byte; when it returns true a checked frame is available
 * from `frame()` until the next push. Damaged frames are counted and dropped; the decoder resynchronises
 * at the next 0x00. The body buffer is the caller's (kMaxBodySize bytes hold any frame).
 */
class FrameDecoder {
public:
    FrameDecoder(uint8_t* buffer, size_t capacity);

    /** Consumes one byte from the line; true when it completed a good frame. */
    bool push(uint8_t byte);

    /** The last good frame; its payload points into the caller's buffer and is valid until the next push. */
    const FrameView& frame() const { return frame_; }

    /** Why the last completed frame was dropped (Status::Ok if it was good). */
    Status lastError() const { return lastError_; }

    const LinkCounters& counters() const { return counters_; }
    void resetCounters();

    /** Forgets a partly received frame (e.g. after the port was reopened). */
    void reset();

    /** The check every frame from now on must pass: the one the link negotiated (docs/protocol.md). */
    void setCheck(FrameCheck check) { check_ = check; }
    FrameCheck check() const { return check_; }

private:
    bool endOfFrame();
    uint8_t* buffer_;
    size_t capacity_;
    size_t size_;
    uint8_t blockLeft_;   ///< data bytes left in the current COBS block; 0 = the next byte is a code
    bool zeroPending_;    ///< the current block ends in an implicit zero, emitted if another block follows
    bool started_;        ///< at least one code byte since the last delimiter
    bool overflow_;       ///< this frame is too long; skip to the next delimiter
    FrameCheck check_ = FrameCheck::Crc16;
    FrameView frame_;
    Status lastError_;
    LinkCounters counters_;
};

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

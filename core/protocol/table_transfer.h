// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Tables larger than one frame travel in chunks of whole elements, each
// tagged with its element offset. The sender walks the table; the receiver
// assembles it into a caller-owned buffer strictly in order, so that a lost
// chunk shows up as a gap and never as a table that looks complete.
#include "core/protocol/messages.h"

namespace crawlerlab {
namespace core {
namespace protocol {

/** Elements of `table` that fit in one chunk of at most `maxPayload` payload bytes (0 if none fit). */
uint16_t chunkCapacity(TableId table, size_t maxPayload = kMaxPayload);

/**
 * Splits elements [first, end) of a table into chunk messages. `bytes` is the little-endian image of the
 * whole table (element i at bytes + i * tableElementSize); it must outlive the messages. The host uses it
 * for WriteTableChunk commands, the robot for the chunks of a ReadTable response.
 */
class TableSender {
public:
    TableSender(TableId table, const uint8_t* bytes, uint16_t first, uint16_t end, size_t maxPayload = kMaxPayload);

    bool done() const { return offset_ >= end_; }
    uint16_t offset() const { return offset_; }

    /**
     * The chunk at offset() as a command (`response` false) or as a response frame, which carries
     * FlagMore unless it is the last; then advances. Call only while !done().
     */
    Message next(uint8_t seq, bool response);

    /** Continues from `offset` (the robot's OutOfOrder detail, or a retry of the chunk just sent). */
    void rewind(uint16_t offset) { offset_ = offset < first_ ? first_ : offset; }

    /** CRC-16 of the little-endian bytes of elements [first, end): the WriteTableBegin checksum. */
    uint16_t crc() const;

private:
    TableId table_;
    const uint8_t* bytes_;
    uint16_t first_, end_, offset_, perChunk_;
};

/** What TableAssembler made of a chunk or of finish(). */
enum class ChunkResult : uint8_t {
    Accepted,          ///< stored (possibly again: a chunk at or before the next offset is idempotent)
    NotActive,         ///< no transfer was begun, or it already finished
    WrongTable,        ///< the chunk belongs to another table
    Gap,               ///< the chunk starts after expectedOffset(): a chunk in between was lost
    BeyondEnd,         ///< the chunk reaches past the announced end
    Incomplete,        ///< finish() before every element arrived
    ChecksumMismatch,  ///< finish(): the assembled bytes do not match the announced CRC
};

/** The NAK code the robot answers a rejected chunk or commit with. */
ErrorCode errorCodeFor(ChunkResult result);

/**
 * Assembles chunks of elements [first, first + count) into `buffer` (the caller's, at least
 * count * tableElementSize bytes; element `first` lands at buffer[0]). finish() says whether the table is
 * complete and checked; only then may the caller apply it. The robot assembles writes into a staging
 * buffer, the host assembles reads.
 */
class TableAssembler {
public:
    TableAssembler(uint8_t* buffer, size_t capacity);

    /** Starts a transfer; with `checkCrc`, finish() also compares crc16 of the bytes with `crc`. */
    bool begin(TableId table, uint16_t first, uint16_t count, bool checkCrc = false, uint16_t crc = 0);

    ChunkResult accept(const TableChunk& chunk);

    /** Ends the transfer: Accepted only if every element arrived and the CRC (if any) matches. */
    ChunkResult finish();

    /** Drops the transfer (e.g. the host gave up); nothing received counts any more. */
    void abort() { active_ = false; }

    bool active() const { return active_; }
    bool complete() const { return active_ && next_ == end_; }
    TableId table() const { return table_; }
    /** The element offset the next chunk must start at or before. */
    uint16_t expectedOffset() const { return next_; }
    uint16_t end() const { return end_; }

private:
    uint8_t* buffer_;
    size_t capacity_;
    TableId table_;
    uint16_t first_, end_, next_, crc_;
    bool checkCrc_, active_;
};

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

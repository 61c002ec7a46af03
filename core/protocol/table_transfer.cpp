// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/table_transfer.h"

namespace crawlerlab {
namespace core {
namespace protocol {
namespace {
const size_t kChunkHeaderBytes = 3;  // table id, element offset
}

uint16_t chunkCapacity(TableId table, size_t maxPayload) {
    const uint8_t size = tableElementSize(static_cast<uint8_t>(table));
    if (maxPayload > kMaxPayload) maxPayload = kMaxPayload;
    if (size == 0 || maxPayload <= kChunkHeaderBytes) return 0;
    return static_cast<uint16_t>((maxPayload - kChunkHeaderBytes) / size);
}

TableSender::TableSender(TableId table, const uint8_t* bytes, uint16_t first, uint16_t end, size_t maxPayload)
    : table_(table), bytes_(bytes), first_(first), end_(end), offset_(first),
      perChunk_(chunkCapacity(table, maxPayload)) {
    if (perChunk_ == 0) offset_ = end_;  // nothing can be sent: report done rather than loop forever
}

Message TableSender::next(uint8_t seq, bool response) {
    const uint16_t left = static_cast<uint16_t>(end_ - offset_);
    const uint16_t count = left < perChunk_ ? left : perChunk_;
    const uint8_t size = tableElementSize(static_cast<uint8_t>(table_));
    Message m = makeTableChunk(seq, response, table_, offset_, count, bytes_ + static_cast<size_t>(offset_) * size);
    offset_ = static_cast<uint16_t>(offset_ + count);
    if (response && offset_ < end_) m.flags |= FlagMore;
    return m;
}

uint16_t TableSender::crc() const {
    const uint8_t size = tableElementSize(static_cast<uint8_t>(table_));
    return crc16(bytes_ + static_cast<size_t>(first_) * size, static_cast<size_t>(end_ - first_) * size);
}

ErrorCode errorCodeFor(ChunkResult result) {
    switch (result) {
    case ChunkResult::Gap: return ErrorCode::OutOfOrder;
    case ChunkResult::BeyondEnd: return ErrorCode::OutOfRange;
    case ChunkResult::Incomplete: return ErrorCode::Incomplete;
    case ChunkResult::ChecksumMismatch: return ErrorCode::ChecksumMismatch;
    default: return ErrorCode::NoTransfer;
    }
}

TableAssembler::TableAssembler(uint8_t* buffer, size_t capacity)
    : buffer_(buffer), capacity_(capacity), table_(TableId::Rewards), first_(0), end_(0), next_(0), crc_(0),
      checkCrc_(false), active_(false) {}

bool TableAssembler::begin(TableId table, uint16_t first, uint16_t count, bool checkCrc, uint16_t crc) {
    const uint8_t size = tableElementSize(static_cast<uint8_t>(table));
    const uint32_t end = static_cast<uint32_t>(first) + count;
    active_ = false;
    if (size == 0 || count == 0 || end > 0xFFFFu || static_cast<size_t>(count) * size > capacity_) return false;
    table_ = table;
    first_ = first;
    end_ = static_cast<uint16_t>(end);
    next_ = first;
    checkCrc_ = checkCrc;
    crc_ = crc;
    active_ = true;
    return true;
}

ChunkResult TableAssembler::accept(const TableChunk& chunk) {
    if (!active_) return ChunkResult::NotActive;
    if (chunk.table != static_cast<uint8_t>(table_)) return ChunkResult::WrongTable;
    const uint32_t chunkEnd = static_cast<uint32_t>(chunk.offset) + chunk.count;
    if (chunk.offset < first_ || chunkEnd > end_ || chunk.count == 0) return ChunkResult::BeyondEnd;
    // Strictly in order: anything after a gap is refused, so the gap is re-sent rather than papered over.
    if (chunk.offset > next_) return ChunkResult::Gap;
    const uint8_t size = tableElementSize(chunk.table);
    uint8_t* to = buffer_ + static_cast<size_t>(chunk.offset - first_) * size;
    const size_t bytes = static_cast<size_t>(chunk.count) * size;
    for (size_t i = 0; i < bytes; ++i) to[i] = chunk.data[i];
    if (chunkEnd > next_) next_ = static_cast<uint16_t>(chunkEnd);
    return ChunkResult::Accepted;
}

ChunkResult TableAssembler::finish() {
    if (!active_) return ChunkResult::NotActive;
    if (next_ != end_) return ChunkResult::Incomplete;
    active_ = false;
    if (checkCrc_) {
        const size_t bytes = static_cast<size_t>(end_ - first_) * tableElementSize(static_cast<uint8_t>(table_));
        if (crc16(buffer_, bytes) != crc_) return ChunkResult::ChecksumMismatch;
    }
    return ChunkResult::Accepted;
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

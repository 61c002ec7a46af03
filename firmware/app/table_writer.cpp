// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/app/table_writer.h"

#include "firmware/hal/hal.h"

namespace crawlerlab {
namespace firmware {

namespace proto = core::protocol;

namespace {

// Staged elements take the table's own size (Q16.16 Q values are narrowed to int16 as they arrive), so
// the largest staging is R or Q, states * 4 int16, the size of the saved table.
const uint16_t kStagingBytes = kSavedTableBytes;
const bool kStagingShared = kEepromHeaderSize + kSavedTableBytes + kStagingBytes > HAL_EEPROM_SIZE;
const int kQWireShift = 16 - core::kQFractionBits;

uint8_t stagedSize(uint8_t table) { return table == static_cast<uint8_t>(proto::TableId::Values) ? 4 : 2; }

WriteResult accepted() { return WriteResult{true, proto::ErrorCode::UnknownType, 0}; }
WriteResult rejected(proto::ErrorCode code, uint16_t detail = 0) { return WriteResult{false, code, detail}; }

}  // namespace

uint16_t TableWriter::stagingAddress() {
    return kStagingShared ? kEepromHeaderSize : kEepromHeaderSize + kSavedTableBytes;
}

WriteResult TableWriter::begin(const Learner& learner, const proto::TableBegin& begin) {
    active_ = false;  // a new Begin discards any unfinished transfer
    if (!learner.hasTable(begin.table)) return rejected(proto::ErrorCode::Unsupported);
    if (begin.count != Learner::tableSize(begin.table)) return rejected(proto::ErrorCode::OutOfRange, 2);
    if (kStagingShared) {
        const uint16_t invalid = 0;  // the staged bytes overwrite the saved table: its header must not survive
        hal_eeprom_write(0, &invalid, sizeof invalid);
    }
    table_ = begin.table;
    next_ = 0;
    end_ = begin.count;
    expectedCrc_ = begin.crc;
    crc_ = proto::kCrcInit;
    active_ = true;
    return accepted();
}

WriteResult TableWriter::chunk(const proto::TableChunk& chunk) {
    if (!active_ || chunk.table != table_) return rejected(proto::ErrorCode::NoTransfer);
    if (chunk.offset > next_) return rejected(proto::ErrorCode::OutOfOrder, next_);
    if (static_cast<uint32_t>(chunk.offset) + chunk.count > end_) return rejected(proto::ErrorCode::OutOfRange, 2);
    const uint8_t size = proto::tableElementSize(table_);
    // Elements before next_ arrived already (a chunk sent again): only the new tail counts.
    const uint16_t skip = next_ - chunk.offset;
    if (skip >= chunk.count) return accepted();
    const uint8_t* data = chunk.data + skip * size;
    crc_ = proto::crc16(data, (chunk.count - skip) * size, crc_);  // over the wire bytes, as the host computed it
    const uint8_t staged = stagedSize(table_);
    for (uint16_t i = skip; i < chunk.count; ++i, data += size, ++next_) {
        uint8_t element[4] = {data[0], data[1], 0, 0};
        if (table_ == static_cast<uint8_t>(proto::TableId::QValues)) {
            const int32_t q = (proto::readI32(data) + (1L << (kQWireShift - 1))) >> kQWireShift;  // round
            proto::writeU16(element, static_cast<uint16_t>(q > core::kInt16Max   ? core::kInt16Max
                                                           : q < core::kInt16Min ? core::kInt16Min
                                                                                 : q));
        } else if (staged == 4) {
            element[2] = data[2];
            element[3] = data[3];
        }
        hal_eeprom_write(stagingAddress() + next_ * staged, element, staged);
    }
    return accepted();
}

WriteResult TableWriter::commit(Learner& learner, uint8_t table) {
    if (!active_ || table != table_) return rejected(proto::ErrorCode::NoTransfer);
    if (next_ != end_) return rejected(proto::ErrorCode::Incomplete, next_);
    active_ = false;
    if (crc_ != expectedCrc_ || !learner.hasTable(table)) return rejected(proto::ErrorCode::ChecksumMismatch);
    const uint8_t staged = stagedSize(table_);
    for (uint16_t i = 0; i < end_; ++i) {
        uint8_t element[4];
        hal_eeprom_read(stagingAddress() + i * staged, element, staged);
        if (table_ == static_cast<uint8_t>(proto::TableId::QValues))  // back to Q16.16, exactly
            proto::writeU32(element, static_cast<uint32_t>(static_cast<int32_t>(proto::readI16(element)) * (1L << kQWireShift)));
        learner.writeElement(table_, i, element);
    }
    learner.tableWritten(table_);
    return accepted();
}

static_assert(kEepromHeaderSize + kStagingBytes <= HAL_EEPROM_SIZE, "the staging area fits the EEPROM");

}  // namespace firmware
}  // namespace crawlerlab

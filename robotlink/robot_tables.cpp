// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// RobotLink's table transfers (docs/protocol.md, "Tables"). On a clean link a
// read is one burst and a write uses the robot's whole payload; after losses
// both shrink their frames, because at 2 % byte loss a 70-byte frame gets
// through only one time in four, a 20-byte one two times in three.
#include <algorithm>

#include "robotlink/robot_link.h"

namespace crawlerlab::robot {

namespace {
const size_t kFrameWire = 12;        // delimiters, COBS code, header, length, CRC-16 and CRC-32
const uint16_t kSmallestChunk = 11;  // payload bytes: the chunk header and 4 rewards or 2 values
}  // namespace

void RobotLink::adapt(int attempts) {
    const uint16_t largest = std::min<uint16_t>(hello_.maxPayload, proto::kMaxPayload);
    if (attempts > 1) {
        chunkPayload_ = std::max<uint16_t>(kSmallestChunk, chunkPayload_ / 2);
        cleanTransfers_ = 0;
    } else if (++cleanTransfers_ >= 4) {
        chunkPayload_ = std::min<uint16_t>(largest, chunkPayload_ * 2);
        cleanTransfers_ = 0;
    }
}

std::vector<uint8_t> RobotLink::readTable(proto::TableId table) {
    if (hello_.rows == 0) throw LinkError(LinkError::Kind::Protocol, "no hello yet: the table sizes are unknown");
    const uint16_t size = tableSize(table);
    const uint8_t element = proto::tableElementSize(static_cast<uint8_t>(table));
    std::vector<uint8_t> bytes(static_cast<size_t>(size) * element);
    proto::TableAssembler assembler(bytes.data(), bytes.size());
    assembler.begin(table, 0, size);
    const uint16_t largest = std::min<uint16_t>(hello_.maxPayload, proto::kMaxPayload);
    int idle = 0;  // requests in a row that brought nothing new
    while (!assembler.complete()) {
        const uint16_t offset = assembler.expectedOffset();
        // Clean link: the rest in one burst. Noisy: one short chunk per request, so each loss costs little.
        const uint16_t perChunk = proto::chunkCapacity(table, chunkPayload_);
        const uint16_t left = static_cast<uint16_t>(size - offset);
        const uint16_t count = chunkPayload_ >= largest ? left : std::min(left, perChunk);
        const proto::Message request = proto::makeReadTable(nextSeq(), table, offset, count);
        uint8_t frame[proto::kMaxWireSize];
        const size_t length = proto::encodeMessage(request, frame, sizeof frame, check_);
        if (!transport_.write(frame, length))
            throw LinkError(LinkError::Kind::Disconnected, "disconnected: the serial port went away");
        stats_.bytesSent += length;
        const int timeout = timeoutMs(length, largest + kFrameWire);
        bool burstEnded = false, gap = false, refused = false;
        proto::ErrorReport nak{};
        // The timer restarts with every chunk of the burst.
        while (!burstEnded && receive(transport_.nowMs() + timeout, [&](const proto::Message& m) {
            if (!m.isResponse() || m.seq != request.seq || m.type != proto::MessageType::ReadTable) return false;
            if (m.isNak()) {
                refused = true;
                nak = m.error;
            } else if (assembler.accept(m.chunk) == proto::ChunkResult::Gap) {
                gap = true;  // a chunk in between was lost; the rest of the burst is useless
            }
            burstEnded = refused || !m.hasMore();
            return true;
        })) {
        }
        if (refused) {
            ++stats_.naks;
            throw LinkError(LinkError::Kind::Nak, "the robot refused the read: " + errorName(nak.code), nak.code,
                            nak.detail);
        }
        const bool progress = assembler.expectedOffset() > offset;
        adapt(burstEnded && !gap ? 1 : 2);
        if (progress) {
            idle = 0;
        } else if (++idle > options_.retries) {
            throw LinkError(LinkError::Kind::Disconnected,
                            "disconnected: no answer to " + std::to_string(idle) + " table reads",
                            LinkError::NoAnswerToReads, static_cast<uint16_t>(idle));
        } else {
            ++stats_.framesRetried;
        }
    }
    assembler.finish();
    return bytes;
}

void RobotLink::writeTable(proto::TableId table, const std::vector<uint8_t>& bytes) {
    if (hello_.rows == 0) throw LinkError(LinkError::Kind::Protocol, "no hello yet: the table sizes are unknown");
    const uint16_t size = tableSize(table);
    if (bytes.size() != static_cast<size_t>(size) * proto::tableElementSize(static_cast<uint8_t>(table)))
        throw LinkError(LinkError::Kind::Protocol, "the table does not match the robot's grid");
    // The whole table's CRC, checked by the robot at the commit: a damaged upload is never applied.
    const uint16_t crc = proto::TableSender(table, bytes.data(), 0, size).crc();
    transact(proto::makeWriteTableBegin(nextSeq(), table, size, crc), 0);
    uint16_t offset = 0;
    for (int round = 0;; ++round) {
        while (offset < size) {
            proto::TableSender sender(table, bytes.data(), 0, size, chunkPayload_);
            sender.rewind(offset);
            const proto::Message chunk = sender.next(nextSeq(), false);
            try {
                adapt(transact(chunk, 0).attempts);
                offset = sender.offset();
            } catch (const LinkError& e) {
                if (e.kind != LinkError::Kind::Nak || e.code != static_cast<uint8_t>(proto::ErrorCode::OutOfOrder))
                    throw;
                offset = e.detail;  // the robot says where to continue
            }
        }
        try {
            transact(proto::makeWriteTableCommit(nextSeq(), table), 0);
            return;
        } catch (const LinkError& e) {
            const bool incomplete =
                e.kind == LinkError::Kind::Nak && e.code == static_cast<uint8_t>(proto::ErrorCode::Incomplete);
            if (!incomplete || round >= 3) throw;
            offset = e.detail;
        }
    }
}

}  // namespace crawlerlab::robot

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The invariants the protocol fuzz target checks, each against a second,
// deliberately plain model of what docs/protocol.md and the headers promise.
#include <cstdint>
#include <vector>

#include "core/protocol/duplicate_filter.h"
#include "core/protocol/frame_decoder.h"
#include "core/protocol/table_transfer.h"

namespace crawlerlab::fuzz {

namespace proto = core::protocol;

/** Prints `what` and aborts, so libFuzzer keeps the input as a crash. */
[[noreturn]] void fail(const char* what);

/**
 * A parsed message encodes again (encodeMessage), and the encoded frame decodes to the very frame it came
 * from (same header, payload and CRC; only the Hello reply's reserved byte is written as 0), and parses
 * to a message that encodes to the same bytes.
 */
void checkRoundTrip(const proto::FrameView& frame, const proto::Message& message);

/** The frames a whole line holds, decoded segment by segment with cobsDecode() and checkFrameBody(). */
struct BlockFrame {
    bool good;
    std::vector<uint8_t> body;  ///< the decoded body of a good frame
};
std::vector<BlockFrame> blockDecode(const uint8_t* line, size_t size, size_t capacity);

/** Checks a TableAssembler against the rules of table_transfer.h while the messages drive it. */
class AssemblerModel {
public:
    explicit AssemblerModel(size_t capacity);
    /** WriteTableBegin (as the robot stages a write) or a ReadTable request (as the host reads). */
    void begin(proto::TableId table, uint16_t first, uint16_t count, bool checkCrc, uint16_t crc);
    void accept(const proto::TableChunk& chunk);
    void finish();

private:
    std::vector<uint8_t> buffer_;  ///< exactly `capacity` bytes, so AddressSanitizer sees any overrun
    proto::TableAssembler assembler_;
    std::vector<uint8_t> expected_;  ///< the bytes the accepted chunks wrote
    bool active_ = false, checkCrc_ = false;
    uint8_t table_ = 0;
    uint16_t first_ = 0, end_ = 0, next_ = 0, crc_ = 0;
};

/** Checks a DuplicateFilter against the last command it was told to remember. */
class DuplicateModel {
public:
    DuplicateModel();
    /** The robot's handling of one good frame (firmware/app/robot_link.cpp): a retry, or execute and remember. */
    void handle(const proto::FrameView& frame);

private:
    uint8_t cache_[proto::wireSizeFor(proto::kMinPayload)];
    proto::DuplicateFilter filter_;
    bool valid_ = false;
    proto::FrameView last_{};
    std::vector<uint8_t> response_;
};

/** Sends `image` through TableSender, the wire and a decoder into a TableAssembler: it must arrive whole. */
void checkTableTransfer(proto::TableId table, const std::vector<uint8_t>& image, size_t maxPayload);

}  // namespace crawlerlab::fuzz

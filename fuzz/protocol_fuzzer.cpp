// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Fuzz target: arbitrary bytes on the serial line, received by both ends of
// the robot link as they receive it. The robot's decoder (bodies for its
// 64-byte payload limit) feeds the duplicate filter as robot_link.cpp does;
// the host's (the full 128) feeds parseMessage() and a TableAssembler as the
// host link does. Checked besides crashes and sanitizer reports:
//   - the streaming decoder finds exactly the frames cobsDecode() and
//     checkFrameBody() find segment by segment, and counts every other one;
//   - every parsed message re-encodes to the frame it came from;
//   - the assembler and the duplicate filter keep their documented rules;
//   - COBS round-trips the input, and TableSender -> wire -> TableAssembler
//     delivers a table made of the input bytes whole.
#include <cstring>

#include "fuzz/fuzz_targets.h"
#include "fuzz/protocol_fuzz_checks.h"

namespace {

using namespace crawlerlab::fuzz;

/** The bytes of a good frame's body, which the decoder keeps in its buffer around the payload view. */
bool sameBody(const proto::FrameView& frame, const BlockFrame& expected) {
    const size_t length = size_t{frame.payloadLength} + proto::kFrameOverhead;
    return expected.good && expected.body.size() == length &&
           std::memcmp(frame.payload - proto::kHeaderSize, expected.body.data(), length) == 0;
}

uint32_t framesCounted(const proto::LinkCounters& c) {
    return c.framesGood + c.badCobs + c.tooShort + c.tooLong + c.badCrc + c.badLength + c.badHeader;
}

/** The host's use of a good frame: parse, and drive the table assembler with table messages. */
void hostReceives(const proto::FrameView& frame, AssemblerModel& tables) {
    proto::Message m;
    if (proto::parseMessage(frame, m) != proto::Status::Ok) return;
    checkRoundTrip(frame, m);
    using proto::MessageType;
    if (m.isNak()) return;
    if (m.type == MessageType::WriteTableBegin) {
        tables.begin(static_cast<proto::TableId>(m.begin.table), 0, m.begin.count, true, m.begin.crc);
    } else if (m.type == MessageType::ReadTable && !m.isResponse()) {
        tables.begin(static_cast<proto::TableId>(m.range.table), m.range.offset, m.range.count, false, 0);
    } else if (m.type == MessageType::WriteTableChunk || (m.type == MessageType::ReadTable && m.isResponse())) {
        tables.accept(m.chunk);
    } else if (m.type == MessageType::WriteTableCommit) {
        tables.finish();
    }
}

void checkCobs(const uint8_t* data, size_t size) {
    std::vector<uint8_t> encoded(size + size / 254 + 1), decoded(size);
    size_t written = 0, back = 0;
    if (proto::cobsEncode(data, size, encoded.data(), encoded.size(), written) != proto::Status::Ok)
        fail("cobsEncode() needs more than its documented bound");
    if (std::memchr(encoded.data(), 0, written) != nullptr) fail("cobsEncode() wrote a zero");
    if (proto::cobsDecode(encoded.data(), written, decoded.data(), decoded.size(), back) != proto::Status::Ok ||
        back != size || (size != 0 && std::memcmp(decoded.data(), data, size) != 0))
        fail("cobsDecode(cobsEncode(x)) != x");
}

}  // namespace

void crawlerlab::fuzz::protocolOneInput(const uint8_t* data, size_t size) {
    uint8_t robotBody[proto::bodySizeFor(proto::kMinPayload)];
    uint8_t hostBody[proto::kMaxBodySize];
    proto::FrameDecoder robot(robotBody, sizeof robotBody);
    proto::FrameDecoder host(hostBody, sizeof hostBody);
    const std::vector<BlockFrame> robotFrames = blockDecode(data, size, sizeof robotBody);
    const std::vector<BlockFrame> hostFrames = blockDecode(data, size, sizeof hostBody);
    DuplicateModel duplicates;
    AssemblerModel tables(4 * 200);  // an 10x10 robot's Q table would not fit: some begins must fail
    size_t segments = 0;
    for (size_t i = 0; i < size; ++i) {
        const bool robotGood = robot.push(data[i]);
        const bool hostGood = host.push(data[i]);
        if (data[i] != 0 || (i > 0 && data[i - 1] == 0) || i == 0) {
            if (robotGood || hostGood) fail("a frame completed other than at the delimiter ending a segment");
        } else {
            if (robotGood != robotFrames[segments].good || hostGood != hostFrames[segments].good)
                fail("the streaming decoder and cobsDecode() + checkFrameBody() disagree about a frame");
            if (robotGood && !sameBody(robot.frame(), robotFrames[segments])) fail("robot decoder: another body");
            if (hostGood && !sameBody(host.frame(), hostFrames[segments])) fail("host decoder: another body");
            ++segments;
        }
        if (robotGood) duplicates.handle(robot.frame());
        if (hostGood) hostReceives(host.frame(), tables);
    }
    if (segments != hostFrames.size()) fail("the block decoder found other segments");
    if (framesCounted(robot.counters()) != segments || framesCounted(host.counters()) != segments)
        fail("the link counters do not count every frame exactly once");
    checkCobs(data, size);
    if (size >= 2) {
        const std::vector<uint8_t> image(data + 2, data + size);
        checkTableTransfer(static_cast<proto::TableId>(data[0] % 3), image, data[1]);
    }
}

CRAWLERLAB_FUZZ_ENTRY(crawlerlab::fuzz::protocolOneInput)

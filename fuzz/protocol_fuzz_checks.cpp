// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "fuzz/protocol_fuzz_checks.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace crawlerlab::fuzz {

void fail(const char* what) {
    std::fprintf(stderr, "protocol_fuzzer: %s\n", what);
    std::abort();
}

namespace {

/** Pushes a whole encoded frame through a fresh decoder; exactly its last byte must complete one good frame. */
proto::FrameView decodeOne(proto::FrameDecoder& decoder, const uint8_t* wire, size_t length) {
    int good = 0;
    proto::FrameView frame{};
    for (size_t i = 0; i < length; ++i) {
        if (!decoder.push(wire[i])) continue;
        if (i + 1 != length) fail("an encoded frame completes before its last byte");
        frame = decoder.frame();
        ++good;
    }
    if (good != 1) fail("an encoded frame does not decode as one good frame");
    return frame;
}

}  // namespace

void checkRoundTrip(const proto::FrameView& frame, const proto::Message& message) {
    uint8_t wire[proto::kMaxWireSize];
    const size_t length = proto::encodeMessage(message, wire, sizeof wire);
    if (length == 0) fail("a parsed message does not encode");
    uint8_t body[proto::kMaxBodySize];
    proto::FrameDecoder decoder(body, sizeof body);
    const proto::FrameView again = decodeOne(decoder, wire, length);
    if (again.header.type != frame.header.type || again.header.seq != frame.header.seq ||
        again.header.flags != frame.header.flags || again.payloadLength != frame.payloadLength)
        fail("a re-encoded message has another header or payload length");
    // The Hello reply's last byte is reserved: the parser ignores it, the encoder writes 0.
    const bool helloReply = message.type == proto::MessageType::Hello && message.isResponse() && !message.isNak();
    for (size_t k = 0; k < frame.payloadLength; ++k) {
        if (helloReply && k == 12) {
            if (again.payload[k] != 0) fail("the Hello reply's reserved byte is not written as 0");
            continue;
        }
        if (again.payload[k] != frame.payload[k]) fail("a re-encoded message has another payload");
    }
    if (!helloReply && again.crc != frame.crc) fail("a re-encoded message has another CRC");
    proto::Message reparsed;
    if (proto::parseMessage(again, reparsed) != proto::Status::Ok) fail("a re-encoded message does not parse");
    uint8_t wire2[proto::kMaxWireSize];
    const size_t length2 = proto::encodeMessage(reparsed, wire2, sizeof wire2);
    if (length2 != length || std::memcmp(wire, wire2, length) != 0) fail("encode(parse(encode(m))) != encode(m)");
}

std::vector<BlockFrame> blockDecode(const uint8_t* line, size_t size, size_t capacity) {
    std::vector<BlockFrame> frames;
    const size_t limit = std::min(capacity, proto::kMaxBodySize);
    std::vector<uint8_t> out(limit);
    size_t start = 0;
    for (size_t i = 0; i < size; ++i) {
        if (line[i] != 0) continue;
        if (i > start) {  // back-to-back delimiters are not frames
            BlockFrame f{false, {}};
            size_t written = 0;
            proto::FrameView view;
            if (proto::cobsDecode(line + start, i - start, out.data(), limit, written) == proto::Status::Ok &&
                proto::checkFrameBody(out.data(), written, view) == proto::Status::Ok) {
                f.good = true;
                f.body.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(written));
            }
            frames.push_back(std::move(f));
        }
        start = i + 1;
    }
    return frames;
}

AssemblerModel::AssemblerModel(size_t capacity) : buffer_(capacity), assembler_(buffer_.data(), capacity) {}

void AssemblerModel::begin(proto::TableId table, uint16_t first, uint16_t count, bool checkCrc, uint16_t crc) {
    const bool ok = assembler_.begin(table, first, count, checkCrc, crc);
    const uint8_t size = proto::tableElementSize(static_cast<uint8_t>(table));
    const bool expected =
        size != 0 && count != 0 && uint32_t{first} + count <= 0xFFFFu && size_t{count} * size <= buffer_.size();
    if (ok != expected) fail("TableAssembler::begin() accepted or refused against its contract");
    active_ = ok;
    if (!ok) return;
    table_ = static_cast<uint8_t>(table);
    first_ = first;
    end_ = static_cast<uint16_t>(first + count);
    next_ = first;
    checkCrc_ = checkCrc;
    crc_ = crc;
    expected_.assign(size_t{count} * size, 0);
}

void AssemblerModel::accept(const proto::TableChunk& chunk) {
    const proto::ChunkResult result = assembler_.accept(chunk);
    proto::ChunkResult expected = proto::ChunkResult::Accepted;
    const uint32_t chunkEnd = uint32_t{chunk.offset} + chunk.count;
    if (!active_)
        expected = proto::ChunkResult::NotActive;
    else if (chunk.table != table_)
        expected = proto::ChunkResult::WrongTable;
    else if (chunk.offset < first_ || chunkEnd > end_ || chunk.count == 0)
        expected = proto::ChunkResult::BeyondEnd;
    else if (chunk.offset > next_)
        expected = proto::ChunkResult::Gap;
    if (result != expected) fail("TableAssembler::accept() answered against the in-order rule");
    if (result == proto::ChunkResult::Accepted) {
        const uint8_t size = proto::tableElementSize(table_);
        std::memcpy(expected_.data() + size_t(chunk.offset - first_) * size, chunk.data, size_t{chunk.count} * size);
        next_ = static_cast<uint16_t>(std::max<uint32_t>(next_, chunkEnd));
    }
    if (active_ && (assembler_.expectedOffset() != next_ || assembler_.complete() != (next_ == end_)))
        fail("TableAssembler's expected offset is not the end of the data received in order");
    const size_t received = size_t(next_ - first_) * proto::tableElementSize(table_);
    if (active_ && std::memcmp(buffer_.data(), expected_.data(), received) != 0)
        fail("TableAssembler's buffer differs from the accepted chunks");
}

void AssemblerModel::finish() {
    const proto::ChunkResult result = assembler_.finish();
    proto::ChunkResult expected = proto::ChunkResult::Accepted;
    if (!active_)
        expected = proto::ChunkResult::NotActive;
    else if (next_ != end_)
        expected = proto::ChunkResult::Incomplete;
    else {
        active_ = false;
        if (checkCrc_ && proto::crc16(expected_.data(), expected_.size()) != crc_)
            expected = proto::ChunkResult::ChecksumMismatch;
    }
    if (result != expected) fail("TableAssembler::finish() answered against its contract");
    if (assembler_.active() != active_) fail("TableAssembler is (in)active against its contract");
}

DuplicateModel::DuplicateModel() : filter_(cache_, sizeof cache_) {}

void DuplicateModel::handle(const proto::FrameView& frame) {
    if (frame.header.flags != 0) return;  // the robot executes commands only
    const bool retry = valid_ && last_.header.seq == frame.header.seq && last_.header.type == frame.header.type &&
                       last_.crc == frame.crc;
    if (filter_.isRetry(frame) != retry) fail("DuplicateFilter::isRetry() disagrees with the last command remembered");
    if (retry) {
        if (filter_.responseLength() != response_.size() ||
            std::memcmp(filter_.response(), response_.data(), response_.size()) != 0)
            fail("DuplicateFilter's cached response is not the one remembered");
        return;
    }
    // As firmware/app/robot_link.cpp answers: an ACK, or the NAK of a bad command; silence for bad flags.
    proto::Message command;
    const proto::Status status = proto::parseMessage(frame, command);
    const proto::MessageType type = static_cast<proto::MessageType>(frame.header.type);
    proto::Message response;
    if (status == proto::Status::Ok) {
        if (type == proto::MessageType::ReadTable || type == proto::MessageType::Hello) {
            filter_.forget();  // a multi-frame answer is not cached; a Hello starts a new session
            valid_ = false;
            if (type == proto::MessageType::ReadTable) return;
        }
        response = proto::makeAck(type, frame.header.seq);
    } else if (status == proto::Status::BadLength) {
        response = proto::makeNak(type, frame.header.seq, proto::ErrorCode::BadLength);
    } else if (status == proto::Status::OutOfRange) {
        response = proto::makeNak(type, frame.header.seq, proto::ErrorCode::OutOfRange, 1);
    } else if (status == proto::Status::UnknownType) {
        response = proto::makeNak(type, frame.header.seq, proto::ErrorCode::UnknownType);
    } else {
        return;
    }
    uint8_t wire[proto::kMaxWireSize];
    const size_t length = proto::encodeMessage(response, wire, sizeof wire);
    filter_.remember(frame, wire, length);
    valid_ = length != 0 && length <= sizeof cache_;
    if (valid_) {
        last_ = frame;
        response_.assign(wire, wire + length);
    }
    if (filter_.isRetry(frame) != valid_) fail("DuplicateFilter does not recognise the command just remembered");
}

void checkTableTransfer(proto::TableId table, const std::vector<uint8_t>& image, size_t maxPayload) {
    const uint8_t size = proto::tableElementSize(static_cast<uint8_t>(table));
    const uint16_t count = static_cast<uint16_t>(std::min<size_t>(image.size() / size, 1024));
    if (count == 0) return;
    const size_t bytes = size_t{count} * size;
    proto::TableSender sender(table, image.data(), 0, count, maxPayload);
    if (sender.crc() != proto::crc16(image.data(), bytes)) fail("TableSender::crc() is not the CRC of the table");
    const uint16_t perChunk = proto::chunkCapacity(table, maxPayload);
    if (perChunk == 0) {
        if (!sender.done()) fail("a TableSender that cannot send anything is not done");
        return;
    }
    std::vector<uint8_t> received(bytes);
    proto::TableAssembler assembler(received.data(), received.size());
    if (!assembler.begin(table, 0, count, true, sender.crc())) fail("TableAssembler refused a table that fits");
    uint8_t body[proto::kMaxBodySize];
    proto::FrameDecoder decoder(body, sizeof body);
    size_t frames = 0;
    for (uint8_t seq = 0; !sender.done(); ++seq, ++frames) {
        const proto::Message chunk = sender.next(seq, true);
        uint8_t wire[proto::kMaxWireSize];
        const size_t length = proto::encodeMessage(chunk, wire, sizeof wire);
        if (length == 0) fail("a TableSender chunk does not encode");
        const proto::FrameView frame = decodeOne(decoder, wire, length);
        if (frame.payloadLength > std::min(maxPayload, proto::kMaxPayload)) fail("a chunk exceeds the payload limit");
        proto::Message m;
        if (proto::parseMessage(frame, m) != proto::Status::Ok) fail("a TableSender chunk does not parse");
        if (m.hasMore() == sender.done()) fail("FlagMore is not set on exactly the chunks before the last");
        if (assembler.accept(m.chunk) != proto::ChunkResult::Accepted) fail("a chunk sent in order is refused");
    }
    if (frames != (count + perChunk - 1u) / perChunk) fail("TableSender sent more chunks than needed");
    if (assembler.finish() != proto::ChunkResult::Accepted) fail("a table sent whole does not assemble");
    if (std::memcmp(received.data(), image.data(), bytes) != 0) fail("the assembled table differs from the sent one");
}

}  // namespace crawlerlab::fuzz

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The negotiated frame check, the CRC-16 followed by the CRC-32: core's
// table-free CRC-32 against its published check value and against zlib's
// crc32() on random data; such frames against a body built here with zlib's
// CRC; a frame must pass both CRCs; the two framings never accept each other's
// frames; the Hello's offer of the CRC-32.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>

#include "core/rng.h"
#include "tests/core/protocol_test_support.h"

using namespace protocol_test;
using crawlerlab::core::Rng;

namespace {

uint32_t zlibCrc(const uint8_t* data, size_t length) {
    return static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), data, static_cast<uInt>(length)));
}

std::vector<uint8_t> wireOf(const Message& m, FrameCheck check) {
    uint8_t wire[kMaxWireSize];
    const size_t n = encodeMessage(m, wire, sizeof wire, check);
    return std::vector<uint8_t>(wire, wire + n);
}

/** Pushes `wire` into a decoder expecting `check`; the status of the last frame. */
Status decodeWith(FrameCheck check, const std::vector<uint8_t>& wire, FrameView* out = nullptr) {
    static uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    decoder.setCheck(check);
    bool got = false;
    for (uint8_t b : wire) got = decoder.push(b) || got;
    if (!got) got = decoder.push(0);  // the next frame's delimiter ends one whose own delimiter was damaged
    if (got && out) *out = decoder.frame();
    return got ? Status::Ok : decoder.lastError();
}

/** Decodes one CRC-16 frame and parses it; the decoder's or the parser's status. */
Status parseWire(const std::vector<uint8_t>& wire, Message& out) {
    FrameView view{};
    const Status s = decodeWith(FrameCheck::Crc16, wire, &view);
    return s == Status::Ok ? parseMessage(view, out) : s;
}

/** A CRC-16 frame with any payload, also one the encoder would not write. */
std::vector<uint8_t> frameWithPayload(MessageType type, uint8_t flags, const std::vector<uint8_t>& payload) {
    uint8_t wire[kMaxWireSize];
    FrameWriter w(wire, sizeof wire);
    w.begin(FrameHeader{uint8_t(type), 1, flags});
    w.put(payload.data(), payload.size());
    const size_t n = w.finish();
    return std::vector<uint8_t>(wire, wire + n);
}

}  // namespace

TEST(ProtocolCrc32, CheckValueOf123456789Is0xCBF43926) {
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc32(text, sizeof text), 0xCBF43926u);
    EXPECT_EQ(crc32(text + 4, 5, crc32(text, 4)), 0xCBF43926u);  // continued as zlib continues
    EXPECT_EQ(crc32(text, 0), 0u);
}

TEST(ProtocolCrc32, EqualsZlibOnRandomData) {
    Rng rng(4711);
    std::vector<uint8_t> data(600);
    for (int round = 0; round < 2000; ++round) {
        const size_t n = rng.below(static_cast<uint32_t>(data.size() + 1));
        for (size_t i = 0; i < n; ++i) data[i] = uint8_t(rng.below(4) == 0 ? 0 : rng.next());
        ASSERT_EQ(crc32(data.data(), n), zlibCrc(data.data(), n)) << "length " << n << ", round " << round;
    }
}

namespace {

/** The body of a frame with both checks, built here: header, payload, length, CRC-16, then zlib's CRC-32. */
std::vector<uint8_t> bodyWithBothChecks(const std::vector<uint8_t>& covered) {
    std::vector<uint8_t> body = covered;
    body.resize(covered.size() + kCrcSize + kCrc32Size);
    writeU16(body.data() + covered.size(), crc16(covered.data(), covered.size()));
    writeU32(body.data() + covered.size() + kCrcSize, zlibCrc(covered.data(), covered.size()));
    return body;
}

std::vector<uint8_t> wireOfBody(const std::vector<uint8_t>& body) {
    std::vector<uint8_t> wire(kMaxWireSize + 8);
    size_t m = 0;
    if (cobsEncode(body.data(), body.size(), wire.data() + 1, wire.size() - 2, m) != Status::Ok) return {};
    wire[0] = 0;
    wire[m + 1] = 0;
    wire.resize(m + 2);
    return wire;
}

}  // namespace

TEST(ProtocolCrc32, AFrameEndsInItsCrc16AndThenTheZlibCrc32LittleEndian) {
    uint8_t payload[kMaxPayload];
    for (size_t i = 0; i < sizeof payload; ++i) payload[i] = uint8_t(i % 5 == 0 ? 0 : 3 * i);
    uint8_t wire[kMaxWireSize];
    FrameWriter writer(wire, sizeof wire, FrameCheck::Crc32);
    writer.begin(FrameHeader{7, 42, 0});
    writer.put(payload, sizeof payload);
    const size_t n = writer.finish();
    ASSERT_EQ(n, kMaxWireSize) << "the largest frame is the one with both checks";

    std::vector<uint8_t> covered = {uint8_t(0x40 | 7), 42, 0};
    covered.insert(covered.end(), payload, payload + kMaxPayload);
    covered.push_back(uint8_t(kMaxPayload));
    const std::vector<uint8_t> body = bodyWithBothChecks(covered);
    ASSERT_EQ(body.size(), kMaxBodySize);
    EXPECT_EQ(toHex(wire, n), toHex(wireOfBody(body).data(), wireOfBody(body).size()));

    FrameView view{};
    ASSERT_EQ(decodeWith(FrameCheck::Crc32, std::vector<uint8_t>(wire, wire + n), &view), Status::Ok);
    EXPECT_EQ(view.payloadLength, kMaxPayload);
    EXPECT_EQ(view.crc, crc16(covered.data(), covered.size())) << "the CRC-16 identifies retries";
}

TEST(ProtocolCrc32, AFrameMustPassBothChecks) {
    const std::vector<uint8_t> covered = {uint8_t(0x40 | uint8_t(MessageType::GetStatus)), 9, 0, 0};
    std::vector<uint8_t> body = bodyWithBothChecks(covered);
    ASSERT_EQ(decodeWith(FrameCheck::Crc32, wireOfBody(body)), Status::Ok);
    // Another sequence number with a CRC-16 to match but the old CRC-32, and the other way round.
    std::vector<uint8_t> other = covered;
    other[1] = 10;
    const std::vector<uint8_t> good = bodyWithBothChecks(other);
    std::vector<uint8_t> crc16Only = good, crc32Only = good;
    std::copy(body.begin() + 6, body.end(), crc16Only.begin() + 6);        // stale CRC-32
    std::copy(body.begin() + 4, body.begin() + 6, crc32Only.begin() + 4);  // stale CRC-16
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOfBody(good)), Status::Ok);
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOfBody(crc16Only)), Status::BadCrc) << "the CRC-32 is checked";
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOfBody(crc32Only)), Status::BadCrc) << "the CRC-16 is checked";
    // Without the CRC-32 the same frame is the CRC-16 frame every robot knows: the first six bytes of the body.
    EXPECT_EQ(wireOf(makeCommand(MessageType::GetStatus, 9), FrameCheck::Crc16),
              wireOfBody(std::vector<uint8_t>(body.begin(), body.begin() + 6)));
    EXPECT_EQ(wireOf(makeCommand(MessageType::GetStatus, 9), FrameCheck::Crc32), wireOfBody(body));
}

TEST(ProtocolCrc32, EachCheckRefusesTheOthersFrames) {
    const Message m = makeCounterReply(9, -123456);
    EXPECT_EQ(decodeWith(FrameCheck::Crc16, wireOf(m, FrameCheck::Crc16)), Status::Ok);
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOf(m, FrameCheck::Crc32)), Status::Ok);
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOf(m, FrameCheck::Crc16)), Status::BadCrc);
    EXPECT_EQ(decodeWith(FrameCheck::Crc16, wireOf(m, FrameCheck::Crc32)), Status::BadCrc);
    // With both checks the smallest frame is four bytes longer: a CRC-16 frame of an empty payload is too short.
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOf(makeCommand(MessageType::GetStatus, 1), FrameCheck::Crc16)),
              Status::TooShort);
}

TEST(ProtocolCrc32, EverySingleDamagedByteOfACrc32FrameIsCaught) {
    const std::vector<uint8_t> wire = wireOf(makeCounterReply(3, 0x01020304), FrameCheck::Crc32);
    for (size_t i = 0; i < wire.size(); ++i)
        for (int x = 1; x < 256; ++x) {
            std::vector<uint8_t> bad = wire;
            bad[i] = uint8_t(bad[i] ^ x);
            FrameView view{};
            const Status s = decodeWith(FrameCheck::Crc32, bad, &view);
            // A damaged trailing delimiter leaves no frame; a damaged leading one leaves the intact frame.
            if (s == Status::Ok) {
                EXPECT_EQ(i, 0u) << "byte " << i << " ^ " << x;
            }
        }
}

TEST(ProtocolHelloOffer, TheOfferIsOneOptionalByteAndZeroIsRefused) {
    Message m;
    const std::vector<uint8_t> offer = wireOf(makeHello(5, OfferCrc32), FrameCheck::Crc16);
    ASSERT_EQ(parseWire(offer, m), Status::Ok);
    EXPECT_EQ(m.type, MessageType::Hello);
    EXPECT_EQ(m.offer, OfferCrc32);
    ASSERT_EQ(parseWire(wireOf(makeHello(6, 0), FrameCheck::Crc16), m), Status::Ok);
    EXPECT_EQ(m.offer, 0);
    EXPECT_EQ(wireOf(makeHello(6, 0), FrameCheck::Crc16), wireOf(makeCommand(MessageType::Hello, 6), FrameCheck::Crc16))
        << "no offer is the Hello every robot knows";
    EXPECT_EQ(parseWire(frameWithPayload(MessageType::Hello, 0, {0}), m), Status::OutOfRange);
    EXPECT_EQ(parseWire(frameWithPayload(MessageType::Hello, 0, {1, 0}), m), Status::BadLength);
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The CRC-32 frame check: core's table-free CRC-32 against its published check
// value and against zlib's crc32() on random data; frames with the CRC-32
// against a body built here with zlib's CRC; the two checks never accept each
// other's frames; the Hello's offer of the CRC-32.
#include <gtest/gtest.h>
#include <zlib.h>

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

TEST(ProtocolCrc32, AFrameEndsInTheZlibCrcOfItsBodyLittleEndian) {
    uint8_t payload[kMaxPayload];
    for (size_t i = 0; i < sizeof payload; ++i) payload[i] = uint8_t(i % 5 == 0 ? 0 : 3 * i);
    uint8_t wire[kMaxWireSize];
    FrameWriter writer(wire, sizeof wire, FrameCheck::Crc32);
    writer.begin(FrameHeader{7, 42, 0});
    writer.put(payload, sizeof payload);
    const size_t n = writer.finish();
    ASSERT_EQ(n, kMaxWireSize) << "the largest frame is the one with the CRC-32";

    uint8_t body[kMaxBodySize] = {uint8_t(0x40 | 7), 42, 0};
    for (size_t i = 0; i < sizeof payload; ++i) body[3 + i] = payload[i];
    body[3 + kMaxPayload] = uint8_t(kMaxPayload);
    writeU32(body + 4 + kMaxPayload, zlibCrc(body, 4 + kMaxPayload));
    uint8_t expected[kMaxWireSize];
    size_t m = 0;
    ASSERT_EQ(cobsEncode(body, sizeof body, expected, sizeof expected, m), Status::Ok);
    EXPECT_EQ(toHex(wire + 1, n - 2), toHex(expected, m));

    FrameView view{};
    ASSERT_EQ(decodeWith(FrameCheck::Crc32, std::vector<uint8_t>(wire, wire + n), &view), Status::Ok);
    EXPECT_EQ(view.payloadLength, kMaxPayload);
    EXPECT_EQ(view.crc, uint16_t(zlibCrc(body, 4 + kMaxPayload))) << "the low half identifies retries";
}

TEST(ProtocolCrc32, EachCheckRefusesTheOthersFrames) {
    const Message m = makeCounterReply(9, -123456);
    EXPECT_EQ(decodeWith(FrameCheck::Crc16, wireOf(m, FrameCheck::Crc16)), Status::Ok);
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOf(m, FrameCheck::Crc32)), Status::Ok);
    EXPECT_EQ(decodeWith(FrameCheck::Crc32, wireOf(m, FrameCheck::Crc16)), Status::BadCrc);
    EXPECT_EQ(decodeWith(FrameCheck::Crc16, wireOf(m, FrameCheck::Crc32)), Status::BadCrc);
    // The smallest CRC-32 frame is two bytes longer: a CRC-16 frame of an empty payload is too short for it.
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

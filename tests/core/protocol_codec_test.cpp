// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The framing layer of the robot link: CRC-16, COBS, the frame writer and
// the streaming decoder, the robot's duplicate filter.
#include <gtest/gtest.h>

#include "core/protocol/duplicate_filter.h"
#include "core/types.h"
#include "tests/core/protocol_test_support.h"

using namespace protocol_test;
using crawlerlab::core::Up;
using crawlerlab::core::Down;
using crawlerlab::core::Left;

namespace {

std::vector<uint8_t> cobsRoundTrip(const std::vector<uint8_t>& data) {
    std::vector<uint8_t> encoded(data.size() + data.size() / 254 + 2);
    size_t n = 0;
    EXPECT_EQ(cobsEncode(data.data(), data.size(), encoded.data(), encoded.size(), n), Status::Ok);
    encoded.resize(n);
    for (uint8_t b : encoded) EXPECT_NE(b, 0);
    std::vector<uint8_t> decoded(data.size() + 1);
    EXPECT_EQ(cobsDecode(encoded.data(), n, decoded.data(), decoded.size(), n), Status::Ok);
    decoded.resize(n);
    return decoded;
}

std::vector<uint8_t> wireOf(const Message& m) {
    uint8_t wire[kMaxWireSize];
    const size_t n = encodeMessage(m, wire, sizeof wire);
    return std::vector<uint8_t>(wire, wire + n);
}

}  // namespace

TEST(ProtocolCrc, CheckValueOf123456789Is0x29B1) {
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc16(text, sizeof text), 0x29B1);
}

TEST(ProtocolCrc, ContinuingOverPiecesEqualsOneCall) {
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc16(text + 4, 5, crc16(text, 4)), 0x29B1);
    EXPECT_EQ(crc16(text, 0), kCrcInit);
}

TEST(ProtocolCobs, RoundTripsEmptyAndSmallPayloads) {
    EXPECT_EQ(cobsRoundTrip({}), std::vector<uint8_t>{});
    EXPECT_EQ(cobsRoundTrip({0}), std::vector<uint8_t>{0});
    EXPECT_EQ(cobsRoundTrip({1, 2, 3}), (std::vector<uint8_t>{1, 2, 3}));
}

TEST(ProtocolCobs, RoundTripsPayloadsOfManyZeros) {
    for (size_t n : {1u, 2u, 63u, 64u, 69u, 300u}) {
        const std::vector<uint8_t> zeros(n, 0);
        EXPECT_EQ(cobsRoundTrip(zeros), zeros) << n;
        std::vector<uint8_t> alternating(n);
        for (size_t i = 0; i < n; ++i) alternating[i] = i % 2 ? 0 : 0xA5;
        EXPECT_EQ(cobsRoundTrip(alternating), alternating) << n;
    }
}

TEST(ProtocolCobs, RoundTripsTheMaximumFrameAndBlocksLongerThan254) {
    for (size_t n : {kMaxBodySize, size_t(253), size_t(254), size_t(255), size_t(600)}) {
        std::vector<uint8_t> data(n);
        for (size_t i = 0; i < n; ++i) data[i] = uint8_t(1 + i % 255);
        EXPECT_EQ(cobsRoundTrip(data), data) << n;
    }
}

TEST(ProtocolCobs, EncodingMatchesTheStandardExamples) {
    // Cheshire & Baker's examples, as on the COBS Wikipedia page.
    const uint8_t data[] = {0x11, 0x22, 0x00, 0x33};
    uint8_t out[8];
    size_t n = 0;
    ASSERT_EQ(cobsEncode(data, sizeof data, out, sizeof out, n), Status::Ok);
    EXPECT_EQ(toHex(out, n), "0311220233");
}

TEST(ProtocolCobs, DecodingRejectsACodePastTheEndAndEmbeddedZeros) {
    const uint8_t pastEnd[] = {0x05, 0x11, 0x22};
    const uint8_t zero[] = {0x03, 0x11, 0x00};
    uint8_t out[8];
    size_t n = 0;
    EXPECT_EQ(cobsDecode(pastEnd, sizeof pastEnd, out, sizeof out, n), Status::BadCobs);
    EXPECT_EQ(cobsDecode(zero, sizeof zero, out, sizeof out, n), Status::BadCobs);
}

TEST(ProtocolCobs, EncodingIntoATooSmallBufferFails) {
    const uint8_t data[] = {1, 2, 3, 4};
    uint8_t out[4];
    size_t n = 0;
    EXPECT_EQ(cobsEncode(data, sizeof data, out, sizeof out, n), Status::BufferTooSmall);
}

TEST(ProtocolFrameWriter, StuffsTheSameBytesAsEncodingTheWholeBody) {
    uint8_t payload[kMaxPayload];
    for (size_t i = 0; i < sizeof payload; ++i) payload[i] = uint8_t(i % 3 == 0 ? 0 : i);
    uint8_t wire[kMaxWireSize];
    FrameWriter writer(wire, sizeof wire);
    writer.begin(FrameHeader{7, 42, 0});
    writer.put(payload, sizeof payload);
    const size_t n = writer.finish();
    // The buffers are sized for the CRC-32 that follows the CRC-16 when negotiated: four bytes more.
    ASSERT_EQ(n, kMaxWireSize - kCrc32Size);

    uint8_t body[kMaxPayload + kFrameOverhead] = {uint8_t(0x40 | 7), 42, 0};
    for (size_t i = 0; i < sizeof payload; ++i) body[3 + i] = payload[i];
    body[3 + kMaxPayload] = uint8_t(kMaxPayload);
    writeU16(body + 4 + kMaxPayload, crc16(body, 4 + kMaxPayload));
    uint8_t expected[kMaxWireSize];
    size_t m = 0;
    ASSERT_EQ(cobsEncode(body, sizeof body, expected + 1, sizeof expected - 2, m), Status::Ok);
    EXPECT_EQ(toHex(wire + 1, n - 2), toHex(expected + 1, m));
    EXPECT_EQ(wire[0], 0);
    EXPECT_EQ(wire[n - 1], 0);
}

TEST(ProtocolFrameWriter, RefusesAPayloadLongerThanTheMaximum) {
    uint8_t wire[2 * kMaxWireSize];
    FrameWriter writer(wire, sizeof wire);
    writer.begin(FrameHeader{7, 1, 0});
    for (size_t i = 0; i <= kMaxPayload; ++i) writer.put(uint8_t(1));
    EXPECT_EQ(writer.finish(), 0u);
}

TEST(ProtocolFrameWriter, ReportsZeroWhenTheBufferIsTooSmall) {
    uint8_t wire[6];
    FrameWriter writer(wire, sizeof wire);
    writer.begin(FrameHeader{1, 1, 0});
    writer.putU32(0x01020304);
    EXPECT_EQ(writer.finish(), 0u);
}

TEST(ProtocolFrameDecoder, ResynchronisesAtTheNextDelimiterAfterGarbage) {
    std::vector<uint8_t> stream = {0x17, 0x33, 0xFF, 0x02, 0x99};  // garbage with no delimiter
    const std::vector<uint8_t> frame = wireOf(makeCounterReply(9, -42));
    stream.insert(stream.end(), frame.begin(), frame.end());
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    const std::vector<std::string> decoded = decodeAll(decoder, stream);
    ASSERT_EQ(decoded.size(), 1u);
    EXPECT_EQ(decoded[0], "type=ReadCounter seq=9 flags=1 counter=-42");
    EXPECT_EQ(decoder.counters().framesGood, 1u);
    EXPECT_EQ(decoder.counters().badCrc + decoder.counters().badCobs + decoder.counters().tooShort, 1u);
}

TEST(ProtocolFrameDecoder, DropsAndCountsTruncatedCorruptedAndOverlongFrames) {
    const std::vector<uint8_t> good = wireOf(makeSetGamma(3, toQ15(0.9f)));
    std::vector<uint8_t> truncated(good.begin(), good.end() - 3);
    truncated.push_back(0);
    std::vector<uint8_t> corrupted = good;
    corrupted[4] ^= 0x10;
    std::vector<uint8_t> overlong(1, 0);
    overlong.insert(overlong.end(), 200, 0x55);
    overlong.push_back(0);

    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    for (const auto* bytes : {&truncated, &corrupted, &overlong}) EXPECT_TRUE(decodeAll(decoder, *bytes).empty());
    const LinkCounters& c = decoder.counters();
    EXPECT_EQ(c.framesGood, 0u);
    EXPECT_EQ(c.badCrc + c.badCobs + c.tooShort, 2u);
    EXPECT_EQ(c.tooLong, 1u);
    EXPECT_EQ(decodeAll(decoder, good).size(), 1u);
}

TEST(ProtocolFrameDecoder, DropsAFrameWhoseLengthByteDisagreesEvenWithAGoodCrc) {
    uint8_t body[8] = {uint8_t(0x40 | 12), 1, 1, 0x10, 0x20, 3};  // two payload bytes, length says three
    writeU16(body + 6, crc16(body, 6));
    std::vector<uint8_t> wire(11);
    size_t n = 0;
    ASSERT_EQ(cobsEncode(body, sizeof body, wire.data() + 1, 9, n), Status::Ok);
    wire.resize(n + 2);
    wire[0] = wire[n + 1] = 0;
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    EXPECT_TRUE(decodeAll(decoder, wire).empty());
    EXPECT_EQ(decoder.lastError(), Status::BadLength);
    EXPECT_EQ(decoder.counters().badLength, 1u);
}

TEST(ProtocolFrameDecoder, DropsAFrameOfAnotherProtocolVersion) {
    uint8_t body[6] = {uint8_t((2 << 6) | 1), 1, 0, 0};
    writeU16(body + 4, crc16(body, 4));
    std::vector<uint8_t> wire(9);
    size_t n = 0;
    ASSERT_EQ(cobsEncode(body, sizeof body, wire.data() + 1, 7, n), Status::Ok);
    wire.resize(n + 2);
    wire[0] = wire[n + 1] = 0;
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    EXPECT_TRUE(decodeAll(decoder, wire).empty());
    EXPECT_EQ(decoder.lastError(), Status::BadVersion);
    EXPECT_EQ(decoder.counters().badHeader, 1u);
}

TEST(ProtocolDuplicateFilter, DetectsARetriedCommandAndReturnsTheSameResponse) {
    uint8_t cache[kMaxWireSize];
    DuplicateFilter filter(cache, sizeof cache);
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    const std::vector<uint8_t> step = wireOf(makeRemoteStep(77, Left));
    for (uint8_t b : step) decoder.push(b);
    const FrameView first = decoder.frame();
    EXPECT_FALSE(filter.isRetry(first));
    const std::vector<uint8_t> response = wireOf(makeStepReply(77, StepReport{1, 2, Left, 1, 5, 5}));
    filter.remember(first, response.data(), response.size());

    for (uint8_t b : step) decoder.push(b);  // the host's retry: the very same bytes
    EXPECT_TRUE(filter.isRetry(decoder.frame()));
    EXPECT_EQ(std::vector<uint8_t>(filter.response(), filter.response() + filter.responseLength()), response);
}

TEST(ProtocolDuplicateFilter, TreatsANewSequenceNumberOrOtherContentAsANewCommand) {
    uint8_t cache[kMaxWireSize];
    DuplicateFilter filter(cache, sizeof cache);
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    for (uint8_t b : wireOf(makeRemoteStep(5, Up))) decoder.push(b);
    const std::vector<uint8_t> ack = wireOf(makeAck(MessageType::RemoteStep, 5));
    filter.remember(decoder.frame(), ack.data(), ack.size());
    for (uint8_t b : wireOf(makeRemoteStep(6, Up))) decoder.push(b);
    EXPECT_FALSE(filter.isRetry(decoder.frame()));
    for (uint8_t b : wireOf(makeRemoteStep(5, Down))) decoder.push(b);  // same number, new session's command
    EXPECT_FALSE(filter.isRetry(decoder.frame()));
    for (uint8_t b : wireOf(makeRemoteStep(5, Up))) decoder.push(b);
    EXPECT_TRUE(filter.isRetry(decoder.frame()));
    filter.forget();
    EXPECT_FALSE(filter.isRetry(decoder.frame()));
}

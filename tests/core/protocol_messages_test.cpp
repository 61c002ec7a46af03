// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Typed messages of the robot link and the chunked table transfer.
#include <gtest/gtest.h>

#include "core/protocol/table_transfer.h"
#include "tests/core/protocol_test_support.h"

using namespace protocol_test;

namespace {

std::vector<uint8_t> wireOf(const Message& m) {
    uint8_t wire[kMaxWireSize];
    const size_t n = encodeMessage(m, wire, sizeof wire);
    return std::vector<uint8_t>(wire, wire + n);
}

/** Encodes, decodes through the streaming decoder and parses; the status of the parse. */
Status roundTrip(const Message& m, std::string& decoded) {
    const std::vector<uint8_t> wire = wireOf(m);
    EXPECT_FALSE(wire.empty()) << describe(m);
    static uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    for (uint8_t b : wire)
        if (decoder.push(b)) {
            Message out;
            const Status s = parseMessage(decoder.frame(), out);
            decoded = describe(out);
            return s;
        }
    return decoder.lastError();
}

const uint8_t kValues[] = {0, 0, 1, 0, 0x00, 0x80, 0xFE, 0xFF, 0x12, 0x34, 0x56, 0x78};
// Two servo readings in their wire form: ID, error, flags, position, load, voltage, temperature.
const uint8_t kReadings[] = {1, 0x00, 0x03, 0x00, 0x02, 0x2C, 0x01, 111, 31,
                             2, 0x20, 0x05, 0xFF, 0x03, 0x01, 0xFC, 108, 45};

std::vector<Message> everyMessage() {
    const StepReport step{123456, 24, 3, 23, -5, -99999};
    return {makeCommand(MessageType::Hello, 1),
            makeCommand(MessageType::GetStatus, 2),
            makeCommand(MessageType::StartWalking, 3),
            makeCommand(MessageType::StopWalking, 4),
            makeReadTable(5, TableId::QValues, 40, 60),
            makeWriteTableBegin(6, TableId::Values, 25, 0x1234),
            makeTableChunk(7, false, TableId::Values, 3, 3, kValues),
            makeTableChunk(8, true, TableId::Rewards, 97, 3, kValues),
            makeWriteTableCommit(9, TableId::Rewards),
            makeSetGamma(10, toQ15(0.9f)),
            makeSetEpsilon(11, toQ15(1.0f)),
            makeSetAlpha(12, toQ15(0.25f)),
            makeCommand(MessageType::ReadCounter, 13),
            makeCounterReply(13, -2000000000),
            makeCommand(MessageType::ResetCounter, 14),
            makeAck(MessageType::ResetCounter, 14),
            makeSetTelemetry(15, true),
            makeTelemetry(16, step),
            makeRemoteStep(17, 3),
            makeStepReply(17, step),
            makeSetAlgorithm(18, Algorithm::QLearning),
            makeCommand(MessageType::ResetLearning, 19),
            makeCommand(MessageType::SaveToEeprom, 20),
            makeSetExploration(21, Exploration::Counter),
            makeSetExploration(22, Exploration::EpsilonGreedy),
            makeSetSeed(23, 0xFFFFFFFFu),
            makeSetSeed(24, 0),
            makeHelloReply(1, HelloInfo{1, 2, 3, 4, 10, 10, 0x1F, 64, 1, 1, 1, 0}),
            makeStatusReply(2, StatusInfo{ModeWalking, 1, 29491, 3277, 8192, 77, 1000000, 99}),
            makeNak(MessageType::WriteTableChunk, 7, ErrorCode::OutOfOrder, 15),
            makeCommand(MessageType::GetServoStatus, 21),
            makeServoStatusReply(21, ServoStatusInfo{kServoStatusLayout, 2, 3, 4, 5, 2, 2, 0x20, kReadings}),
            makeServoFaultReport(7, ServoStatusInfo{kServoStatusLayout, 2, 1, 0, 0, 1, 1, 0, kReadings}),
            makeHelloReply(1, HelloInfo{1, 0, 3, 1, 5, 5, 0x5F, 128, 1, 1, 1, uint8_t(RobotKind::Lab)}),
            makeNak(MessageType::RemoteStep, 17, ErrorCode::ServoFault, 0x0202)};
}

}  // namespace

TEST(ProtocolMessages, EveryMessageTypeRoundTripsThroughTheWire) {
    bool seen[kLastMessageType + 1] = {};
    for (const Message& m : everyMessage()) {
        std::string decoded;
        EXPECT_EQ(roundTrip(m, decoded), Status::Ok) << describe(m);
        EXPECT_EQ(decoded, describe(m));
        seen[static_cast<int>(m.type)] = true;
    }
    for (int t = 1; t <= kLastMessageType; ++t) {
        if (!isKnownMessageType(static_cast<uint8_t>(t))) continue;
        EXPECT_TRUE(seen[t]) << typeNames()[t];
    }
}

TEST(ProtocolMessages, AWrongPayloadLengthIsRejected) {
    uint8_t wire[kMaxWireSize], buffer[kMaxBodySize];
    FrameWriter writer(wire, sizeof wire);
    writer.begin(FrameHeader{static_cast<uint8_t>(MessageType::SetGamma), 1, 0});
    writer.putU32(0x4000);  // four bytes where the layout has two
    const size_t n = writer.finish();
    FrameDecoder decoder(buffer, sizeof buffer);
    bool got = false;
    for (size_t i = 0; i < n; ++i) got = decoder.push(wire[i]) || got;
    ASSERT_TRUE(got);
    Message m;
    EXPECT_EQ(parseMessage(decoder.frame(), m), Status::BadLength);
}

TEST(ProtocolMessages, ValuesOutsideTheirRangeAreRejected) {
    std::string decoded;
    EXPECT_EQ(roundTrip(makeSetGamma(1, 0x8001), decoded), Status::OutOfRange);
    EXPECT_EQ(roundTrip(makeRemoteStep(1, 4), decoded), Status::OutOfRange);
    EXPECT_EQ(roundTrip(makeReadTable(1, static_cast<TableId>(3), 0, 1), decoded), Status::OutOfRange);
    EXPECT_EQ(roundTrip(makeReadTable(1, TableId::Rewards, 0, 0), decoded), Status::OutOfRange);
    // A Present Load beyond +-1023, the most negative int16 too (its magnitude does not fit an int16).
    for (uint16_t load : {uint16_t(1024), uint16_t(0xFC00), uint16_t(0x8000)}) {
        const uint8_t reading[kServoReadingSize] = {1,          0,   ServoAnswering, 0x00, 0x02, uint8_t(load),
                                                    uint8_t(load >> 8), 110, 30};
        const ServoStatusInfo status{kServoStatusLayout, 1, 0, 0, 0, 0, 0, 0, reading};
        EXPECT_EQ(roundTrip(makeServoStatusReply(1, status), decoded), Status::OutOfRange) << load;
    }
}

TEST(ProtocolMessages, AFlagCombinationWithoutMeaningIsNotEncoded) {
    Message telemetryAsCommand = makeTelemetry(1, StepReport{});
    telemetryAsCommand.flags = 0;
    EXPECT_EQ(encodeMessage(telemetryAsCommand, nullptr, 0), 0u);
    Message moreOnAnAck = makeAck(MessageType::StartWalking, 1);
    moreOnAnAck.flags |= FlagMore;
    uint8_t wire[kMaxWireSize];
    EXPECT_EQ(encodeMessage(moreOnAnAck, wire, sizeof wire), 0u);
}

TEST(ProtocolMessages, FixedPointConversionsRoundAndClamp) {
    EXPECT_EQ(toQ15(0.9f), 29491);
    EXPECT_EQ(toQ15(1.0f), kQ15One);
    EXPECT_EQ(toQ15(2.0f), kQ15One);
    EXPECT_EQ(toQ15(-1.0f), 0);
    EXPECT_FLOAT_EQ(fromQ15(kQ15One), 1.0f);
    EXPECT_EQ(toQ16_16(-1.5f), -98304);
    EXPECT_EQ(toQ16_16(1e12f), INT32_MAX);
    EXPECT_FLOAT_EQ(fromQ16_16(98304), 1.5f);
}

TEST(ProtocolTableTransfer, ATableSentInChunksArrivesCompleteAndChecked) {
    std::vector<uint8_t> rewards(100 * 2);
    for (size_t i = 0; i < rewards.size(); ++i) rewards[i] = uint8_t(i * 7);
    TableSender sender(TableId::Rewards, rewards.data(), 0, 100, kMinPayload);
    std::vector<uint8_t> staging(rewards.size());
    TableAssembler assembler(staging.data(), staging.size());
    ASSERT_TRUE(assembler.begin(TableId::Rewards, 0, 100, true, sender.crc()));
    int chunks = 0;
    while (!sender.done()) {
        const Message m = sender.next(uint8_t(chunks), false);
        EXPECT_LE(m.chunk.count, chunkCapacity(TableId::Rewards, kMinPayload));
        EXPECT_EQ(assembler.accept(m.chunk), ChunkResult::Accepted);
        ++chunks;
    }
    EXPECT_EQ(chunks, 4);  // 30 int16 rewards per 64-byte payload
    EXPECT_EQ(assembler.finish(), ChunkResult::Accepted);
    EXPECT_EQ(staging, rewards);
}

TEST(ProtocolTableTransfer, AFullSizePayloadCarriesRAndVOfA5x5RobotInThreeFrames) {
    EXPECT_EQ(chunkCapacity(TableId::Rewards), 62);
    EXPECT_EQ(chunkCapacity(TableId::Values), 31);
    EXPECT_EQ(chunkCapacity(TableId::Rewards, kMinPayload), 30);
    EXPECT_EQ(chunkCapacity(TableId::Values, 2000), 31);  // never more than the protocol's limit
}

TEST(ProtocolTableTransfer, ReadResponsesCarryMoreOnAllButTheLastChunk) {
    std::vector<uint8_t> values(25 * 4, 0x11);
    TableSender sender(TableId::Values, values.data(), 5, 25, kMinPayload);
    std::vector<uint8_t> flags;
    while (!sender.done()) flags.push_back(sender.next(9, true).flags);
    EXPECT_EQ(flags, (std::vector<uint8_t>{FlagResponse | FlagMore, FlagResponse}));  // 15 + 5 elements
}

TEST(ProtocolTableTransfer, LostChunksNeverReportCompleteWithWrongData) {
    std::vector<uint8_t> values(100 * 4);
    for (size_t i = 0; i < values.size(); ++i) values[i] = uint8_t(i ^ 0x5A);
    for (uint32_t lose = 1; lose < 128; ++lose) {  // every pattern of lost chunks among the first seven
        TableSender sender(TableId::QValues, values.data(), 0, 100, kMinPayload);
        std::vector<uint8_t> staging(values.size(), 0);
        TableAssembler assembler(staging.data(), staging.size());
        ASSERT_TRUE(assembler.begin(TableId::QValues, 0, 100, true, sender.crc()));
        int index = 0;
        while (!sender.done()) {
            const Message m = sender.next(0, false);
            if (!((lose >> index++) & 1)) assembler.accept(m.chunk);
        }
        EXPECT_FALSE(assembler.complete());
        EXPECT_EQ(assembler.finish(), ChunkResult::Incomplete);
        // The sender resumes at the first gap, as the robot's OutOfOrder detail tells it.
        sender.rewind(assembler.expectedOffset());
        while (!sender.done()) EXPECT_EQ(assembler.accept(sender.next(0, false).chunk), ChunkResult::Accepted);
        EXPECT_EQ(assembler.finish(), ChunkResult::Accepted);
        EXPECT_EQ(staging, values);
    }
}

TEST(ProtocolTableTransfer, AChunkAfterAGapIsRefusedWithTheExpectedOffset) {
    std::vector<uint8_t> rewards(100 * 2, 1);
    TableSender sender(TableId::Rewards, rewards.data(), 0, 100, kMinPayload);
    std::vector<uint8_t> staging(rewards.size());
    TableAssembler assembler(staging.data(), staging.size());
    assembler.begin(TableId::Rewards, 0, 100, true, sender.crc());
    EXPECT_EQ(assembler.accept(sender.next(1, false).chunk), ChunkResult::Accepted);
    sender.next(2, false);  // lost
    EXPECT_EQ(assembler.accept(sender.next(3, false).chunk), ChunkResult::Gap);
    EXPECT_EQ(assembler.expectedOffset(), 30);
    EXPECT_EQ(errorCodeFor(ChunkResult::Gap), ErrorCode::OutOfOrder);
}

TEST(ProtocolTableTransfer, ATableWhoseChecksumDiffersIsNotReportedGood) {
    std::vector<uint8_t> values(25 * 4, 7);
    TableSender sender(TableId::Values, values.data(), 0, 25);
    const uint16_t crc = sender.crc();
    values[50] ^= 1;  // the host's copy changed after it announced the checksum
    std::vector<uint8_t> staging(values.size());
    TableAssembler assembler(staging.data(), staging.size());
    assembler.begin(TableId::Values, 0, 25, true, crc);
    while (!sender.done()) assembler.accept(sender.next(0, false).chunk);
    EXPECT_TRUE(assembler.complete());
    EXPECT_EQ(assembler.finish(), ChunkResult::ChecksumMismatch);
}

TEST(ProtocolTableTransfer, ChunksOfAnotherTableOrBeyondTheEndAreRefused) {
    std::vector<uint8_t> staging(25 * 4);
    TableAssembler assembler(staging.data(), staging.size());
    const uint8_t data[8] = {};
    EXPECT_EQ(assembler.accept(TableChunk{1, 0, 2, data}), ChunkResult::NotActive);
    EXPECT_FALSE(assembler.begin(TableId::QValues, 0, 100));  // does not fit the staging buffer
    ASSERT_TRUE(assembler.begin(TableId::Values, 0, 25));
    EXPECT_EQ(assembler.accept(TableChunk{0, 0, 2, data}), ChunkResult::WrongTable);
    EXPECT_EQ(assembler.accept(TableChunk{1, 24, 2, data}), ChunkResult::BeyondEnd);
}

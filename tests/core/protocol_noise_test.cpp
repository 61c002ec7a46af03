// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The radio link loses and corrupts bytes. Random frames with garbage in
// between go through a channel that drops and corrupts bytes; the decoder
// must never accept a frame that was not sent, and must find every frame
// that arrived intact.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/protocol/table_transfer.h"
#include "core/rng.h"
#include "tests/core/protocol_test_support.h"

using namespace protocol_test;
using crawlerlab::core::Rng;

namespace {

Message randomMessage(Rng& rng, uint8_t* data) {
    const uint8_t seq = uint8_t(rng.next());
    const StepReport step{rng.next(), uint16_t(rng.below(100)), uint8_t(rng.below(4)), uint16_t(rng.below(100)),
                          int16_t(rng.next()), int32_t(rng.next())};
    switch (rng.below(6)) {
    case 0: return makeCounterReply(seq, int32_t(rng.next()));
    case 1: return makeSetGamma(seq, uint16_t(rng.below(kQ15One + 1)));
    case 2: return makeTelemetry(seq, step);
    case 3: return makeStepReply(seq, step);
    case 4: return makeCommand(MessageType::StartWalking, seq);
    default: {
        // Chunks with many zero bytes, as tables of small rewards have, and up to the full payload.
        const uint16_t count = uint16_t(1 + rng.below(chunkCapacity(TableId::Values)));
        for (uint16_t i = 0; i < count * 4; ++i) data[i] = rng.below(3) == 0 ? uint8_t(rng.next()) : 0;
        return makeTableChunk(seq, rng.below(2) == 0, TableId::Values, uint16_t(rng.below(85)), count, data);
    }
    }
}

void runNoise(FrameCheck check);

}  // namespace

TEST(ProtocolNoise, NoCorruptedFrameIsAcceptedAndIntactFramesAreAllFound) { runNoise(FrameCheck::Crc16); }

TEST(ProtocolNoise, WithTheCrc32TooNoCorruptedFrameIsAcceptedAndIntactFramesAreAllFound) {
    runNoise(FrameCheck::Crc32);
}

namespace {

void runNoise(FrameCheck check) {
    const int kFrames = 100000;
    const uint32_t kPerMille = 10;  // 1 % dropped and 1 % corrupted bytes
    Rng rng(20240601);
    std::set<std::string> sent;
    uint8_t buffer[kMaxBodySize], data[kMaxPayload];
    FrameDecoder decoder(buffer, sizeof buffer);
    decoder.setCheck(check);
    int intact = 0, accepted = 0, foreign = 0, garbageBytes = 0;

    for (int f = 0; f < kFrames; ++f) {
        const Message m = randomMessage(rng, data);
        uint8_t wire[kMaxWireSize];
        const size_t n = encodeMessage(m, wire, sizeof wire, check);
        ASSERT_GT(n, 0u);
        // The body as the decoder will present it: undo the stuffing of the bytes between the delimiters.
        uint8_t body[kMaxBodySize];
        size_t bodySize = 0;
        ASSERT_EQ(cobsDecode(wire + 1, n - 2, body, sizeof body, bodySize), Status::Ok);
        sent.insert(std::string(reinterpret_cast<const char*>(body), bodySize));

        // Line noise between frames: random bytes, zeros included.
        std::vector<uint8_t> line;
        const uint32_t garbage = rng.below(4) == 0 ? rng.below(40) : 0;
        for (uint32_t i = 0; i < garbage; ++i) line.push_back(uint8_t(rng.next()));
        garbageBytes += int(garbage);
        bool damaged = false;
        for (size_t i = 0; i < n; ++i) {
            const uint32_t roll = rng.below(1000);
            if (roll < kPerMille) {
                damaged = true;  // dropped
            } else if (roll < 2 * kPerMille) {
                damaged = true;
                line.push_back(uint8_t(wire[i] ^ (1 + rng.below(255))));
            } else {
                line.push_back(wire[i]);
            }
        }
        intact += damaged ? 0 : 1;
        for (uint8_t b : line) {
            if (!decoder.push(b)) continue;
            const FrameView& v = decoder.frame();
            const std::string got(reinterpret_cast<const char*>(v.payload - kHeaderSize),
                                  v.payloadLength + frameOverhead(check));
            ++accepted;
            if (!sent.count(got)) ++foreign;
        }
    }
    EXPECT_EQ(foreign, 0) << "frames accepted that were never sent";
    // Every intact frame is found (its own leading delimiter resynchronises the decoder); a damaged
    // frame may still be found only when the damage hit its leading delimiter (the one before it ends it).
    EXPECT_GE(accepted, intact);
    EXPECT_LE(accepted, intact + kFrames / 50);
    const LinkCounters& c = decoder.counters();
    EXPECT_EQ(c.framesGood, uint32_t(accepted));
    const uint32_t dropped = c.badCrc + c.badCobs + c.tooShort + c.tooLong + c.badLength + c.badHeader;
    EXPECT_GT(dropped, uint32_t(kFrames / 10));
    std::printf("%s: %d frames, %d intact, %d accepted, %d garbage bytes; dropped: crc %u cobs %u short %u long %u "
                "length %u header %u\n",
                check == FrameCheck::Crc32 ? "crc32" : "crc16", kFrames, intact, accepted, garbageBytes, c.badCrc,
                c.badCobs, c.tooShort, c.tooLong, c.badLength, c.badHeader);
}

}  // namespace

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The shared vectors (tests/data/protocol/vectors.txt, written by an
// independent Python implementation of docs/protocol.md) against the codec:
// decoding gives the listed fields, encoding the fields gives the bytes; the
// same for the frames with the CRC-16 and the CRC-32 (vectors_crc32.txt).
#include <gtest/gtest.h>

#include <fstream>

#include "tests/core/protocol_test_support.h"

using namespace protocol_test;

namespace {

struct Vector {
    std::string name;
    std::vector<uint8_t> wire;
    std::string fields;
};

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/** vectors.txt has CRC-16 frames; vectors_crc32.txt the same frames with both checks, as after the Hello's offer. */
std::vector<Vector> loadVectors(const char* file = "vectors.txt") {
    std::ifstream in(std::string(CRAWLERLAB_SOURCE_DIR) + "/tests/data/protocol/" + file);
    std::vector<Vector> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t bar1 = line.find('|'), bar2 = line.find('|', bar1 + 1);
        out.push_back({trim(line.substr(0, bar1)), fromHex(trim(line.substr(bar1 + 1, bar2 - bar1 - 1))),
                       trim(line.substr(bar2 + 1))});
    }
    return out;
}

}  // namespace

TEST(ProtocolVectors, FileListsAVectorForEveryMessageType) {
    const std::vector<Vector> vectors = loadVectors();
    ASSERT_GE(vectors.size(), 30u);
    for (int type = 1; type <= kLastMessageType; ++type) {
        if (!isKnownMessageType(static_cast<uint8_t>(type))) continue;
        bool found = false;
        for (const Vector& v : vectors)
            found = found || v.fields.find(std::string("type=") + typeNames()[type] + " ") == 0;
        EXPECT_TRUE(found) << typeNames()[type];
    }
}

TEST(ProtocolVectors, EachFrameDecodesToItsListedFields) {
    uint8_t buffer[kMaxBodySize];
    for (const Vector& v : loadVectors()) {
        FrameDecoder decoder(buffer, sizeof buffer);
        const std::vector<std::string> decoded = decodeAll(decoder, v.wire);
        ASSERT_EQ(decoded.size(), 1u) << v.name;
        EXPECT_EQ(decoded[0], v.fields) << v.name;
    }
}

TEST(ProtocolVectors, EncodingTheFieldsGivesTheFrameByteForByte) {
    for (const Vector& v : loadVectors()) {
        std::vector<uint8_t> storage;
        const Message m = buildMessage(v.fields, storage);
        uint8_t wire[kMaxWireSize];
        const size_t n = encodeMessage(m, wire, sizeof wire);
        EXPECT_EQ(toHex(wire, n, " "), toHex(v.wire.data(), v.wire.size(), " ")) << v.name;
    }
}

TEST(ProtocolVectors, AllFramesBackToBackDecodeInOrder) {
    std::vector<uint8_t> stream;
    std::vector<std::string> expected;
    for (const Vector& v : loadVectors()) {
        stream.insert(stream.end(), v.wire.begin(), v.wire.end());
        expected.push_back(v.fields);
    }
    uint8_t buffer[kMaxBodySize];
    FrameDecoder decoder(buffer, sizeof buffer);
    EXPECT_EQ(decodeAll(decoder, stream), expected);
    EXPECT_EQ(decoder.counters().framesGood, expected.size());
}

TEST(ProtocolVectors, WithBothChecksEachFrameDecodesAndEncodesByteForByte) {
    const std::vector<Vector> plain = loadVectors(), both = loadVectors("vectors_crc32.txt");
    ASSERT_EQ(both.size(), plain.size());
    uint8_t buffer[kMaxBodySize];
    for (size_t i = 0; i < both.size(); ++i) {
        const Vector& v = both[i];
        ASSERT_EQ(v.name, plain[i].name);
        EXPECT_EQ(v.wire.size(), plain[i].wire.size() + kCrc32Size) << v.name;
        FrameDecoder decoder(buffer, sizeof buffer);
        decoder.setCheck(FrameCheck::Crc32);
        const std::vector<std::string> decoded = decodeAll(decoder, v.wire);
        ASSERT_EQ(decoded.size(), 1u) << v.name;
        EXPECT_EQ(decoded[0], v.fields) << v.name;
        FrameDecoder crc16Only(buffer, sizeof buffer);
        EXPECT_TRUE(decodeAll(crc16Only, v.wire).empty()) << v.name << ": not a CRC-16 frame";
        std::vector<uint8_t> storage;
        const Message m = buildMessage(v.fields, storage);
        uint8_t wire[kMaxWireSize];
        const size_t n = encodeMessage(m, wire, sizeof wire, FrameCheck::Crc32);
        EXPECT_EQ(toHex(wire, n, " "), toHex(v.wire.data(), v.wire.size(), " ")) << v.name;
    }
}

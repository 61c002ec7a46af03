// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The Protocol 1.0 parser in garbage: bytes before a header are skipped, a
// candidate with an impossible LENGTH or a bad checksum costs one byte only,
// so a packet a false header swallowed is still found; and on random streams
// it finds exactly what a whole-buffer scan written apart from it finds.
#include "core/dynamixel/dynamixel_parser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/rng.h"

using namespace crawlerlab::core::dynamixel;
using Bytes = std::vector<uint8_t>;

namespace {

struct Found {
    uint8_t id, code;
    Bytes parameters;
    bool good;
    bool operator==(const Found& o) const {
        return id == o.id && code == o.code && parameters == o.parameters && good == o.good;
    }
};

std::vector<Found> stream(const Bytes& bytes, uint16_t window = parserWindowFor(kMaxParameters),
                          ParserCounters* counters = nullptr) {
    std::vector<uint8_t> storage(window);
    PacketParser parser(storage.data(), window);
    std::vector<Found> out;
    for (uint8_t b : bytes) {
        parser.push(b);
        Packet p;
        ParseEvent e;
        while ((e = parser.take(p)) != ParseEvent::None)
            out.push_back({p.id, p.code, Bytes(p.parameters, p.parameters + p.count), e == ParseEvent::Packet});
    }
    if (counters) *counters = parser.counters();
    return out;
}

/**
 * The reference: at the first pair of 0xFF bytes try a packet (further 0xFFs belong to the header: an ID is never
 * 0xFF); a good one is taken whole, a failed one moves the search on to the byte after the header's last pair
 * (starting at any of a run's 0xFFs would reach the same ID and fail the same way).
 */
std::vector<Found> scan(const Bytes& d, size_t window = parserWindowFor(kMaxParameters)) {
    std::vector<Found> out;
    size_t pos = 0;
    const size_t n = d.size();
    while (pos + 1 < n) {
        size_t i = pos;
        while (i + 1 < n && !(d[i] == 0xFF && d[i + 1] == 0xFF)) ++i;
        if (i + 1 >= n) break;
        size_t j = i + 2;
        while (j < n && d[j] == 0xFF) ++j;
        if (j + 1 >= n) break;
        const size_t length = d[j + 1];
        if (length < 2 || length + 4 > window) {
            pos = j - 1;
            continue;
        }
        const size_t last = j + 1 + length;  // the checksum's index
        if (last >= n) break;
        unsigned sum = d[j] + d[j + 1];
        for (size_t k = j + 2; k < last; ++k) sum += d[k];
        const bool good = static_cast<uint8_t>(~sum) == d[last];
        out.push_back({d[j], d[j + 2], Bytes(d.begin() + j + 3, d.begin() + last), good});
        pos = good ? last + 1 : j - 1;
    }
    return out;
}

Bytes packet(uint8_t id, uint8_t code, const Bytes& parameters) {
    uint8_t out[300];
    const size_t n = writePacket(out, sizeof out, id, code, parameters.data(), static_cast<uint8_t>(parameters.size()));
    return Bytes(out, out + n);
}

std::vector<Found> goodOnly(const std::vector<Found>& all) {
    std::vector<Found> out;
    for (const Found& f : all)
        if (f.good) out.push_back(f);
    return out;
}

}  // namespace

TEST(DynamixelParser, APacketAfterGarbageAndExtraHeaderBytesIsFound) {
    Bytes bytes = {0x00, 0x12, 0xFF, 0x34, 0xFF, 0xFF, 0xFF, 0xFF};  // a lone 0xFF, then a long header
    const Bytes status = {0x01, 0x03, 0x00, 0x20, 0xDB};             // e-Manual: Read's answer, 32 degrees
    bytes.insert(bytes.end(), status.begin(), status.end());
    ParserCounters c;
    const std::vector<Found> found = stream(bytes, parserWindowFor(kMaxParameters), &c);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0], (Found{1, 0, {0x20}, true}));
    EXPECT_EQ(c.packets, 1u);
    EXPECT_EQ(c.skippedBytes, 6u);  // 00 12 FF 34 and two of the four header bytes
}

TEST(DynamixelParser, APacketThatAFalseHeaderSwallowedIsStillFound) {
    // FF FF 07 40 announces 64 bytes: the real packet behind it is inside the false one's length.
    Bytes bytes = {0xFF, 0xFF, 0x07, 0x40};
    const Bytes real = packet(2, 0, {0x11, 0x22});
    bytes.insert(bytes.end(), real.begin(), real.end());
    for (int i = 0; i < 70; ++i) bytes.push_back(static_cast<uint8_t>(i));  // the false packet's "rest"
    ParserCounters c;
    const std::vector<Found> found = goodOnly(stream(bytes, parserWindowFor(kMaxParameters), &c));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0], (Found{2, 0, {0x11, 0x22}, true}));
    EXPECT_EQ(c.badChecksums, 1u);
}

TEST(DynamixelParser, AnImpossibleLengthCostsOneByte) {
    ParserCounters c;
    Bytes bytes = {0xFF, 0xFF, 0x01, 0x01};  // LENGTH 1 < 2
    const Bytes real = packet(1, 0, {});
    bytes.insert(bytes.end(), real.begin(), real.end());
    EXPECT_EQ(stream(bytes, parserWindowFor(kMaxParameters), &c).size(), 1u);
    EXPECT_EQ(c.badLengths, 1u);
    // A window for 17 parameters refuses a longer packet, and finds the short one after it.
    Bytes longer = packet(1, 0, Bytes(18, 0x55));
    longer.insert(longer.end(), real.begin(), real.end());
    const std::vector<Found> found = stream(longer, parserWindowFor(17), &c);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].parameters.size(), 0u);
    EXPECT_GE(c.badLengths, 1u);
}

TEST(DynamixelParser, ABadChecksumIsReportedWithItsIdAndTheNextPacketFound) {
    Bytes bad = packet(3, 0, {0x01, 0x02});
    bad.back() ^= 0x01;
    const Bytes good = packet(3, 0, {0x01, 0x02});
    Bytes bytes = bad;
    bytes.insert(bytes.end(), good.begin(), good.end());
    const std::vector<Found> found = stream(bytes);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_FALSE(found[0].good);
    EXPECT_EQ(found[0].id, 3);
    EXPECT_TRUE(found[1].good);
}

TEST(DynamixelParser, SeveralPacketsComeOutOfOneByteAfterAFalseHeader) {
    // The false header's length ends exactly where two real packets end: its failure releases both at once.
    const Bytes a = packet(1, 0, {0x10}), b = packet(2, 0, {0x20});
    Bytes bytes = {0xFF, 0xFF, 0x09, static_cast<uint8_t>(a.size() + b.size())};
    bytes.insert(bytes.end(), a.begin(), a.end());
    bytes.insert(bytes.end(), b.begin(), b.end());
    uint8_t window[parserWindowFor(kMaxParameters)];
    PacketParser parser(window, sizeof window);
    for (size_t i = 0; i + 1 < bytes.size(); ++i) {
        parser.push(bytes[i]);
        Packet p;
        while (parser.take(p) != ParseEvent::None) {
        }
    }
    parser.push(bytes.back());
    std::vector<uint8_t> ids;
    Packet p;
    ParseEvent e;
    while ((e = parser.take(p)) != ParseEvent::None)
        if (e == ParseEvent::Packet) ids.push_back(p.id);
    EXPECT_EQ(ids, (std::vector<uint8_t>{1, 2}));
}

TEST(DynamixelParser, ResetForgetsAnUnfinishedPacket) {
    uint8_t window[32];
    PacketParser parser(window, sizeof window);
    const Bytes half = {0xFF, 0xFF, 0x01, 0x04, 0x00};
    for (uint8_t b : half) parser.push(b);
    Packet p;
    EXPECT_EQ(parser.take(p), ParseEvent::None);
    EXPECT_EQ(parser.pending(), 5u);
    parser.reset();
    EXPECT_EQ(parser.pending(), 0u);
    for (uint8_t b : packet(1, 0, {})) parser.push(b);
    EXPECT_EQ(parser.take(p), ParseEvent::Packet);
}

TEST(DynamixelParser, AFullWindowNeverOverflowsWhenTakeIsSkipped) {
    uint8_t guard[48];
    for (uint8_t& g : guard) g = 0xA5;
    PacketParser parser(guard + 8, 32);
    for (int i = 0; i < 1000; ++i) parser.push(0xFF);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(guard[i], 0xA5);
    for (int i = 40; i < 48; ++i) EXPECT_EQ(guard[i], 0xA5);
    EXPECT_LE(parser.pending(), 32u);
}

TEST(DynamixelParser, OnRandomStreamsItFindsWhatAWholeBufferScanFinds) {
    crawlerlab::core::Rng rng(18);
    size_t packets = 0, damaged = 0;
    for (int run = 0; run < 300; ++run) {
        Bytes bytes;
        const int pieces = 1 + static_cast<int>(rng.below(12));
        for (int k = 0; k < pieces; ++k) {
            switch (rng.below(4)) {
            case 0: {  // garbage rich in header bytes
                const uint32_t n = rng.below(20);
                for (uint32_t i = 0; i < n; ++i) bytes.push_back(rng.below(3) == 0 ? 0xFF : uint8_t(rng.next()));
                break;
            }
            case 1: {  // a damaged packet
                Bytes p = packet(uint8_t(rng.below(254)), uint8_t(rng.next()), Bytes(rng.below(20), 0x33));
                p[2 + rng.below(uint32_t(p.size() - 2))] ^= uint8_t(1 + rng.below(255));
                bytes.insert(bytes.end(), p.begin(), p.end());
                break;
            }
            default: {
                Bytes params(rng.below(30));
                for (uint8_t& b : params) b = uint8_t(rng.next());
                const Bytes p = packet(uint8_t(rng.below(254)), uint8_t(rng.next()), params);
                bytes.insert(bytes.end(), p.begin(), p.end());
            }
            }
        }
        for (uint16_t window : {uint16_t(parserWindowFor(kMaxParameters)), uint16_t(parserWindowFor(17))}) {
            const std::vector<Found> found = stream(bytes, window);
            ASSERT_TRUE(found == scan(bytes, window)) << "run " << run << " window " << window;
            packets += goodOnly(found).size();
            damaged += found.size() - goodOnly(found).size();
        }
    }
    EXPECT_GT(packets, 900u);  // the streams held packets and failures in plenty, not just garbage
    EXPECT_GT(damaged, 200u);
}

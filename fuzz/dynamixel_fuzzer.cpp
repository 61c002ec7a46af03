// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// Fuzz target: arbitrary bytes on the AX-12 bus, pushed one at a time into the
// Protocol 1.0 parser (core/dynamixel) as the lab firmware's UART interrupt and
// a simulated servo push them, with the largest window and with a small one.
// Checked besides crashes and sanitizer reports:
//   - every packet found re-encodes (writePacket) to bytes that stand in the
//     input, after the previous packet found and no later than the byte pushed;
//   - the counters count each event once, and the window never overflows;
//   - what the largest window finds, a small one finds first, unless the
//     largest found a packet too long for the small window (which it rescans);
//   - a clean packet sent after the input is found once every candidate begun
//     in the input has completed, unless one of them passed its checksum.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/dynamixel/dynamixel_parser.h"
#include "fuzz/fuzz_targets.h"

namespace {

namespace dxl = crawlerlab::core::dynamixel;
using Bytes = std::vector<uint8_t>;

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "dynamixel_fuzzer: %s\n", what);
    std::abort();
}

const uint8_t kSmallParameters = 17;

struct Found {
    Bytes packet;  ///< the packet as writePacket() writes it
    size_t end;    ///< one past its last byte in the input
    bool operator==(const Found& o) const { return packet == o.packet && end == o.end; }
};

Bytes encode(const dxl::Packet& p) {
    Bytes out(p.count + dxl::kPacketOverhead);
    if (dxl::writePacket(out.data(), out.size(), p.id, p.code, p.parameters, p.count) != out.size())
        fail("writePacket() refused a packet the parser found");
    return out;
}

/** Pushes `data` through a parser with room for `parameters` parameters; the packets it finds. */
std::vector<Found> parse(const Bytes& data, uint8_t parameters) {
    Bytes window(dxl::parserWindowFor(parameters));
    dxl::PacketParser parser(window.data(), static_cast<uint16_t>(window.size()));
    std::vector<Found> found;
    uint32_t packets = 0, badChecksums = 0;
    size_t searchFrom = 0;  // a packet is taken whole, so the next one starts after it
    for (size_t i = 0; i < data.size(); ++i) {
        parser.push(data[i]);
        dxl::Packet p;
        for (dxl::ParseEvent e; (e = parser.take(p)) != dxl::ParseEvent::None;) {
            if (parser.pending() > window.size()) fail("the parser holds more than its window");
            if (e == dxl::ParseEvent::BadChecksum) {
                ++badChecksums;
                continue;
            }
            ++packets;
            if (p.count > parameters) fail("a packet longer than the window");
            const Bytes bytes = encode(p);
            // The parser takes packets in their order: the first occurrence after the one before.
            const auto stop = data.begin() + static_cast<long>(i + 1);
            const auto first =
                std::search(data.begin() + static_cast<long>(searchFrom), stop, bytes.begin(), bytes.end());
            if (first == stop) fail("a packet that is not in the input");
            const size_t end = static_cast<size_t>(first - data.begin()) + bytes.size();
            found.push_back(Found{bytes, end});
            searchFrom = end;
        }
        if (parser.pending() > window.size()) fail("the parser holds more than its window");
    }
    const dxl::ParserCounters& c = parser.counters();
    if (c.packets != packets || c.badChecksums != badChecksums) fail("the parser's counters miscount its events");
    return found;
}

}  // namespace

void crawlerlab::fuzz::dynamixelOneInput(const uint8_t* data, size_t size) {
    const Bytes input(data, data + size);
    const std::vector<Found> large = parse(input, dxl::kMaxParameters);
    const std::vector<Found> small = parse(input, kSmallParameters);
    const bool longOne = std::any_of(large.begin(), large.end(), [](const Found& f) {
        return f.packet.size() > kSmallParameters + size_t{dxl::kPacketOverhead};
    });
    // Both drop one byte at a candidate too long for the small window, the largest once it has failed its checksum:
    // unless it passed, they make the same choices, the largest later, so it may still wait at the end.
    if (!longOne && (small.size() < large.size() || !std::equal(large.begin(), large.end(), small.begin())))
        fail("the largest window found packets that a small one did not find first");

    // A READ of the present position, as the firmware sends it, after the input, and then enough bytes without a
    // header byte for any candidate that began in the input to complete and fail (or pass) its checksum.
    const uint8_t read[] = {36, 2};
    uint8_t clean[8];
    const size_t cleanSize = dxl::writePacket(clean, sizeof clean, 1, 0x02, read, 2);
    const Found expected{Bytes(clean, clean + cleanSize), size + cleanSize};
    Bytes withClean = input;
    withClean.insert(withClean.end(), clean, clean + cleanSize);
    withClean.insert(withClean.end(), dxl::parserWindowFor(dxl::kMaxParameters), 0x00);
    bool foundClean = false, swallowed = false;
    for (const Found& f : parse(withClean, dxl::kMaxParameters)) {
        if (f == expected)
            foundClean = true;
        else if (f.end > size && f.end - f.packet.size() < expected.end)
            swallowed = true;
    }
    if (!foundClean && !swallowed) fail("a clean packet after the input was lost");
}

CRAWLERLAB_FUZZ_ENTRY(crawlerlab::fuzz::dynamixelOneInput)

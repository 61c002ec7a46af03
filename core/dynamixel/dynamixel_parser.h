// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A Protocol 1.0 packet parser that is fed one byte at a time (as a UART
// interrupt delivers them) and survives garbage: bytes before a header are
// skipped; a candidate whose LENGTH cannot be right or whose checksum fails is
// dropped by one byte only, and the bytes after its first 0xFF are scanned
// again, so a real packet that a false header swallowed is still found. Both
// directions use it: the firmware reads status packets, a simulated servo
// instruction packets. The window is the caller's storage.
#include "core/dynamixel/dynamixel_packet.h"

namespace crawlerlab {
namespace core {
namespace dynamixel {

/** One packet found in the stream. `parameters` points into the parser's window. */
struct Packet {
    uint8_t id;
    uint8_t code;  ///< the instruction, or a status packet's error byte
    const uint8_t* parameters;
    uint8_t count;
};

enum class ParseEvent : uint8_t {
    None,        ///< no complete candidate yet
    Packet,      ///< a packet with a good checksum
    BadChecksum  ///< a complete candidate whose checksum failed (a servo answers it with ErrorChecksum)
};

struct ParserCounters {
    uint32_t packets;
    uint32_t badChecksums;
    uint32_t badLengths;    ///< a LENGTH below 2 or beyond the window
    uint32_t skippedBytes;  ///< bytes that started no packet
};

/** Window bytes needed to accept packets of up to `parameters` parameters. */
constexpr size_t parserWindowFor(size_t parameters) {
    return parameters + kPacketOverhead;
}

class PacketParser {
public:
    /** `window` holds the bytes of the candidate packet; packets longer than it are rejected as bad lengths. */
    PacketParser(uint8_t* window, uint16_t capacity);

    /** Adds one byte. Call take() until it returns None before the next push(). */
    void push(uint8_t byte);

    /**
     * The next event in the bytes pushed so far. After Packet or BadChecksum, `out` is valid until the next
     * push() or take(); several packets may come out of one push() (a false header can hide more than one).
     */
    ParseEvent take(Packet& out);

    /** Forgets the bytes of an unfinished candidate (a new exchange on the bus, or the 100 ms byte gap). */
    void reset();

    const ParserCounters& counters() const { return counters_; }
    /** Bytes held for the current candidate. */
    uint16_t pending() const { return size_; }

private:
    void drop(uint16_t n);

    uint8_t* window_;
    uint16_t capacity_;
    uint16_t size_;
    uint16_t consumed_;  ///< bytes of the packet handed out last, dropped at the next push() or take()
    ParserCounters counters_;
};

}  // namespace dynamixel
}  // namespace core
}  // namespace crawlerlab

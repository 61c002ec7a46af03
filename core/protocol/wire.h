// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The lowest layer of the robot link (docs/protocol.md): the frame checks
// (CRC-16, CRC-32), COBS, the frame header and a frame writer that stuffs bytes as they are produced, so
// neither end needs a second buffer for the unstuffed frame. Freestanding:
// this compiles with avr-g++ 5.4 for the ATmega32.
#include <stddef.h>
#include <stdint.h>

namespace crawlerlab {
namespace core {
namespace protocol {

/** The protocol version carried in the top two bits of every frame's first byte. */
const uint8_t kProtocolVersion = 1;

/**
 * Largest payload of any frame: the protocol's limit and the host's buffer size. A robot may take less
 * (its 2 KB of SRAM): it announces its own limit in the hello (HelloInfo::maxPayload, at least
 * kMinPayload), and the host never sends it a longer frame. Tables go in chunks.
 */
const size_t kMaxPayload = 128;

/** Every robot accepts payloads of this size; the robot-side buffers are kMinPayload-based at the least. */
const size_t kMinPayload = 64;

/**
 * Header bytes (version/type, sequence number, flags), the trailer's payload-length byte and the check bytes of
 * every frame. The length sits after the payload because the writer streams and learns it only at the end.
 * It is redundant with the frame's size on purpose: a lost or inserted byte changes the size by one, which
 * the length always catches, and damage that scrambles the frame must pass it (1 in 256) as well as the
 * check (CRC-16: 1 in 65 536; CRC-16 and CRC-32 together: 1 in 2.8 * 10^14).
 */
const size_t kHeaderSize = 3;
const size_t kLengthSize = 1;
const size_t kCrcSize = 2;    ///< the CRC-16 every link starts with
const size_t kCrc32Size = 4;  ///< the CRC-32 both ends add after the CRC-16 when the Hello negotiated it
/** The smallest frame body (an empty payload with the CRC-16). */
const size_t kFrameOverhead = kHeaderSize + kLengthSize + kCrcSize;

/**
 * The check that ends every frame. A link starts with the CRC-16 alone; after a Hello in which the host offered
 * the CRC-32 and the robot announced CapCrc32, every frame carries the CRC-16 and then the CRC-32, both over
 * header, payload and length, and must pass both (docs/protocol.md, "Frame check"). Keeping the CRC-16 makes
 * the two checks one of 48 bits: their generators are coprime, so random damage passes both with about 2^-48.
 */
enum class FrameCheck : uint8_t { Crc16 = 0, Crc32 = 1 };

constexpr size_t checkSize(FrameCheck check) { return check == FrameCheck::Crc32 ? kCrcSize + kCrc32Size : kCrcSize; }
/** Header, length byte and check: the body of a frame with an empty payload. */
constexpr size_t frameOverhead(FrameCheck check) { return kHeaderSize + kLengthSize + checkSize(check); }

/** Largest frame body (header + payload + length + both checks) before COBS stuffing: the decoder's buffer. */
const size_t kMaxBodySize = kMaxPayload + kHeaderSize + kLengthSize + kCrcSize + kCrc32Size;

/** Frame body and wire size for a payload limit (a robot's buffers for its announced maxPayload, either check). */
constexpr size_t bodySizeFor(size_t maxPayload) {
    return maxPayload + kHeaderSize + kLengthSize + kCrcSize + kCrc32Size;
}
constexpr size_t wireSizeFor(size_t maxPayload) { return 1 + 1 + bodySizeFor(maxPayload) + 1; }

/**
 * Largest frame on the wire: leading delimiter, COBS overhead (one code byte; bodies stay below 254 bytes),
 * body and trailing delimiter. The size of a transmit buffer that holds any frame.
 */
const size_t kMaxWireSize = 1 + 1 + kMaxBodySize + 1;

/** Bits of the header's flags byte. The remaining bits are reserved: a frame with any of them set is dropped. */
enum FrameFlag : uint8_t {
    FlagResponse = 0x01,     ///< an answer to the command with the same sequence number
    FlagNak = 0x02,          ///< the command failed; the payload is an ErrorReport (only with FlagResponse)
    FlagMore = 0x04,         ///< more frames of this response follow (a table read in chunks)
    FlagUnsolicited = 0x08,  ///< sent by the robot on its own (telemetry); never answered
};
const uint8_t kKnownFlags = FlagResponse | FlagNak | FlagMore | FlagUnsolicited;

/** Outcome of every codec call. Frames that fail are dropped and counted, never applied. */
enum class Status : uint8_t {
    Ok = 0,
    BufferTooSmall,  ///< the caller's buffer cannot hold the result
    BadCobs,         ///< a COBS code byte points past the end of the frame
    TooShort,        ///< fewer bytes than header + length + check
    TooLong,         ///< more than kMaxBodySize bytes before the delimiter, or a payload above kMaxPayload
    BadCrc,          ///< the frame's CRC-16, or with FrameCheck::Crc32 its CRC-16 or its CRC-32, does not match
    BadVersion,      ///< the version bits are not kProtocolVersion
    BadFlags,        ///< a reserved flag bit is set, or NAK/MORE without RESPONSE
    UnknownType,     ///< the type is not one of MessageType
    BadLength,       ///< the length byte disagrees with the frame, or the length does not fit the type's layout
    OutOfRange,      ///< a field's value is outside its documented range
};

/** Initial value of CRC-16/CCITT-FALSE. */
const uint16_t kCrcInit = 0xFFFF;

/**
 * CRC-16/CCITT-FALSE (polynomial 0x1021, init 0xFFFF, no reflection, no final XOR); check value of
 * "123456789" is 0x29B1. Pass the previous result as `crc` to continue over more bytes.
 */
uint16_t crc16(const uint8_t* data, size_t length, uint16_t crc = kCrcInit);

/** One byte of crc16(), for callers that see bytes one at a time. */
uint16_t crc16Update(uint16_t crc, uint8_t byte);

/** Initial register of CRC-32 (crc32Update() runs on the register; crc32() applies the final XOR). */
const uint32_t kCrc32Init = 0xFFFFFFFFu;

/**
 * CRC-32 as zlib and Ethernet compute it (polynomial 0x04C11DB7 reflected, init and final XOR 0xFFFFFFFF); check
 * value of "123456789" is 0xCBF43926. Pass a previous result as `crc` to continue over more bytes, as with zlib.
 */
uint32_t crc32(const uint8_t* data, size_t length, uint32_t crc = 0);

/** One byte into the CRC-32 register (without the final XOR), for the frame writer's streaming. */
uint32_t crc32Update(uint32_t reg, uint8_t byte);

/**
 * COBS-encodes `length` bytes into `out` (no delimiters). Writes at most `length + length / 254 + 1` bytes;
 * `written` is the encoded size. BufferTooSmall if `capacity` is not enough.
 */
Status cobsEncode(const uint8_t* data, size_t length, uint8_t* out, size_t capacity, size_t& written);

/**
 * Decodes one COBS block (without delimiters) into `out`; `written` is the decoded size. BadCobs if the
 * input contains a zero or a code byte points past the end.
 */
Status cobsDecode(const uint8_t* data, size_t length, uint8_t* out, size_t capacity, size_t& written);

/** Little-endian field access: both ends use it, whatever their own byte order. */
inline uint16_t readU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline int16_t readI16(const uint8_t* p) { return static_cast<int16_t>(readU16(p)); }
inline uint32_t readU32(const uint8_t* p) {
    return static_cast<uint32_t>(readU16(p)) | (static_cast<uint32_t>(readU16(p + 2)) << 16);
}
inline int32_t readI32(const uint8_t* p) { return static_cast<int32_t>(readU32(p)); }
inline void writeU16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
inline void writeU32(uint8_t* p, uint32_t v) {
    writeU16(p, static_cast<uint16_t>(v));
    writeU16(p + 2, static_cast<uint16_t>(v >> 16));
}

/** The three header bytes. `type` is the bare message type (0..63), without the version bits. */
struct FrameHeader {
    uint8_t type;
    uint8_t seq;
    uint8_t flags;
};

/** A checked frame body: header, a view of the payload inside the caller's buffer, and the frame's CRC. */
struct FrameView {
    FrameHeader header;
    const uint8_t* payload;
    uint8_t payloadLength;
    /**
     * The frame's CRC-16 (in every frame); with equal sequence numbers and types it identifies a retried command
     * (a retry is the identical frame).
     */
    uint16_t crc;
};

/**
 * Checks a COBS-decoded body (header, payload, length, check): size, check, length byte, version and flags. The
 * payload is not interpreted here (parseMessage() does that); `out.payload` points into `body`.
 */
Status checkFrameBody(const uint8_t* body, size_t length, FrameView& out, FrameCheck check = FrameCheck::Crc16);

/**
 * Writes one frame, COBS-stuffing each byte as it arrives: delimiter, stuffed header, payload, length and
 * CRC, delimiter. The leading delimiter ends whatever garbage the receiver collected before the frame.
 * Usage: begin(), put...() the payload, finish(). If the buffer runs out, finish() returns 0.
 */
class FrameWriter {
public:
    FrameWriter(uint8_t* out, size_t capacity, FrameCheck check = FrameCheck::Crc16)
        : out_(out), capacity_(capacity), check_(check) {
        begin(FrameHeader{0, 0, 0});
    }

    /** Starts a frame (the version bits are added here). */
    void begin(const FrameHeader& header);
    void put(uint8_t byte);
    void put(const uint8_t* data, size_t length);
    void putU16(uint16_t v);
    void putU32(uint32_t v);

    /** Appends the length, the check and the delimiter; the frame's size on the wire, or 0 if it did not fit. */
    size_t finish();

private:
    void putStuffed(uint8_t byte);
    uint8_t* out_;
    size_t capacity_;
    size_t size_;
    size_t codeAt_;
    size_t bodySize_;
    uint16_t crc_;    ///< the CRC-16, in every frame
    uint32_t crc32_;  ///< the CRC-32 register, appended after the CRC-16 with FrameCheck::Crc32
    FrameCheck check_;
    bool overflow_;
};

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/protocol/wire.h"

namespace crawlerlab {
namespace core {
namespace protocol {

uint16_t crc16Update(uint16_t crc, uint8_t byte) {
    // Bitwise rather than a 512-byte table: the ATmega32's flash and RAM are worth more than the few
    // hundred cycles per byte, which the 19200-baud link (8 300 cycles per byte at 16 MHz) never notices.
    crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(byte) << 8));
    for (int bit = 0; bit < 8; ++bit) {
        crc = (crc & 0x8000u) ? static_cast<uint16_t>((crc << 1) ^ 0x1021u) : static_cast<uint16_t>(crc << 1);
    }
    return crc;
}

uint16_t crc16(const uint8_t* data, size_t length, uint16_t crc) {
    for (size_t i = 0; i < length; ++i) crc = crc16Update(crc, data[i]);
    return crc;
}

Status cobsEncode(const uint8_t* data, size_t length, uint8_t* out, size_t capacity, size_t& written) {
    written = 0;
    if (capacity == 0) return Status::BufferTooSmall;
    size_t codeAt = 0;
    size_t size = 1;
    uint8_t code = 1;
    for (size_t i = 0; i < length; ++i) {
        if (data[i] != 0) {
            if (size >= capacity) return Status::BufferTooSmall;
            out[size++] = data[i];
            ++code;
        }
        // A zero ends the block; so does a full block of 254 data bytes (code 0xFF has no implicit zero).
        if (data[i] == 0 || code == 0xFF) {
            out[codeAt] = code;
            if (size >= capacity) return Status::BufferTooSmall;
            codeAt = size++;
            code = 1;
        }
    }
    out[codeAt] = code;
    written = size;
    return Status::Ok;
}

Status cobsDecode(const uint8_t* data, size_t length, uint8_t* out, size_t capacity, size_t& written) {
    written = 0;
    size_t size = 0;
    size_t i = 0;
    while (i < length) {
        const uint8_t code = data[i++];
        if (code == 0 || i + code - 1 > length) return Status::BadCobs;
        for (uint8_t k = 1; k < code; ++k) {
            if (data[i] == 0) return Status::BadCobs;
            if (size >= capacity) return Status::BufferTooSmall;
            out[size++] = data[i++];
        }
        // Every block but a full one stands for a following zero, except at the very end of the frame.
        if (code != 0xFF && i < length) {
            if (size >= capacity) return Status::BufferTooSmall;
            out[size++] = 0;
        }
    }
    written = size;
    return Status::Ok;
}

Status checkFrameBody(const uint8_t* body, size_t length, FrameView& out, FrameCheck check) {
    const size_t overhead = frameOverhead(check);
    if (length < overhead) return Status::TooShort;
    if (length > kMaxBodySize || length - overhead > kMaxPayload) return Status::TooLong;
    const size_t covered = length - checkSize(check);
    const uint16_t crc = readU16(body + covered);
    if (crc16(body, covered) != crc) return Status::BadCrc;
    if (check == FrameCheck::Crc32 && crc32(body, covered) != readU32(body + covered + kCrcSize)) return Status::BadCrc;
    const size_t payloadLength = length - overhead;
    if (body[covered - 1] != payloadLength) return Status::BadLength;
    if ((body[0] >> 6) != kProtocolVersion) return Status::BadVersion;
    const uint8_t flags = body[2];
    if ((flags & ~kKnownFlags) != 0) return Status::BadFlags;
    if ((flags & (FlagNak | FlagMore)) != 0 && (flags & FlagResponse) == 0) return Status::BadFlags;
    out.header.type = static_cast<uint8_t>(body[0] & 0x3F);
    out.header.seq = body[1];
    out.header.flags = flags;
    out.payload = body + kHeaderSize;
    out.payloadLength = static_cast<uint8_t>(payloadLength);
    out.crc = crc;
    return Status::Ok;
}

void FrameWriter::begin(const FrameHeader& header) {
    size_ = 0;
    bodySize_ = 0;
    crc_ = kCrcInit;
    crc32_ = kCrc32Init;
    overflow_ = capacity_ < 2;
    if (!overflow_) {
        out_[size_++] = 0;  // leading delimiter
        codeAt_ = size_++;  // the first code byte, filled in when its block ends
    }
    put(static_cast<uint8_t>((kProtocolVersion << 6) | (header.type & 0x3F)));
    put(header.seq);
    put(header.flags);
}

void FrameWriter::putStuffed(uint8_t byte) {
    if (overflow_) return;
    ++bodySize_;
    if (byte != 0) {
        if (size_ >= capacity_) {
            overflow_ = true;
            return;
        }
        out_[size_++] = byte;
    }
    const size_t code = size_ - codeAt_;
    if (byte == 0 || code == 0xFF) {
        out_[codeAt_] = static_cast<uint8_t>(code);
        if (size_ >= capacity_) {
            overflow_ = true;
            return;
        }
        codeAt_ = size_++;
    }
}

void FrameWriter::put(uint8_t byte) {
    crc_ = crc16Update(crc_, byte);
    if (check_ == FrameCheck::Crc32) crc32_ = crc32Update(crc32_, byte);
    putStuffed(byte);
}

void FrameWriter::put(const uint8_t* data, size_t length) {
    for (size_t i = 0; i < length; ++i) put(data[i]);
}

void FrameWriter::putU16(uint16_t v) {
    put(static_cast<uint8_t>(v));
    put(static_cast<uint8_t>(v >> 8));
}

void FrameWriter::putU32(uint32_t v) {
    putU16(static_cast<uint16_t>(v));
    putU16(static_cast<uint16_t>(v >> 16));
}

size_t FrameWriter::finish() {
    const size_t payloadLength = bodySize_ - kHeaderSize;
    put(static_cast<uint8_t>(payloadLength));
    const uint16_t crc = crc_;
    const uint32_t crc32Value = crc32_ ^ kCrc32Init;
    for (size_t i = 0; i < kCrcSize; ++i) putStuffed(static_cast<uint8_t>(crc >> (8 * i)));
    if (check_ == FrameCheck::Crc32)
        for (size_t i = 0; i < kCrc32Size; ++i) putStuffed(static_cast<uint8_t>(crc32Value >> (8 * i)));
    if (overflow_ || payloadLength > kMaxPayload || size_ >= capacity_) return 0;
    out_[codeAt_] = static_cast<uint8_t>(size_ - codeAt_);
    out_[size_++] = 0;  // trailing delimiter
    return size_;
}

}  // namespace protocol
}  // namespace core
}  // namespace crawlerlab

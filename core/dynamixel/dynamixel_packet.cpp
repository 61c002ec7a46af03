// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "core/dynamixel/dynamixel_packet.h"

namespace crawlerlab {
namespace core {
namespace dynamixel {

const char* statusErrorName(uint8_t bit) {
    switch (bit) {
    case ErrorInputVoltage: return "input voltage";
    case ErrorAngleLimit: return "angle limit";
    case ErrorOverheating: return "overheating";
    case ErrorRange: return "range";
    case ErrorChecksum: return "checksum";
    case ErrorOverload: return "overload";
    case ErrorInstruction: return "instruction";
    default: return nullptr;
    }
}

uint8_t checksum(uint8_t id, uint8_t length, uint8_t code, const uint8_t* parameters, uint8_t count) {
    // The sum is taken modulo 256 as it goes; only its low byte counts (e-Manual, "Instruction Checksum").
    uint8_t sum = static_cast<uint8_t>(id + length + code);
    for (uint8_t i = 0; i < count; ++i) sum = static_cast<uint8_t>(sum + parameters[i]);
    return static_cast<uint8_t>(~sum);
}

size_t writePacket(uint8_t* out, size_t capacity, uint8_t id, uint8_t code, const uint8_t* parameters, uint8_t count) {
    if (count > kMaxParameters || capacity < size_t{count} + kPacketOverhead) return 0;
    const uint8_t length = static_cast<uint8_t>(count + 2);
    out[0] = kHeaderByte;
    out[1] = kHeaderByte;
    out[2] = id;
    out[3] = length;
    out[4] = code;
    for (uint8_t i = 0; i < count; ++i) out[5 + i] = parameters[i];
    out[5 + count] = checksum(id, length, code, parameters, count);
    return size_t{count} + kPacketOverhead;
}

size_t writePing(uint8_t* out, size_t capacity, uint8_t id) {
    return writePacket(out, capacity, id, static_cast<uint8_t>(Instruction::Ping), nullptr, 0);
}

size_t writeRead(uint8_t* out, size_t capacity, uint8_t id, uint8_t address, uint8_t length) {
    const uint8_t parameters[2] = {address, length};
    return writePacket(out, capacity, id, static_cast<uint8_t>(Instruction::Read), parameters, 2);
}

size_t writeWrite(uint8_t* out, size_t capacity, uint8_t id, uint8_t address, const uint8_t* data, uint8_t count,
                  bool registered) {
    // The address goes first: the data is copied in place behind it, so no second buffer is needed.
    if (count >= kMaxParameters || capacity < size_t{count} + 1 + kPacketOverhead) return 0;
    uint8_t* parameters = out + 5;
    parameters[0] = address;
    for (uint8_t i = 0; i < count; ++i) parameters[1 + i] = data[i];
    const Instruction instruction = registered ? Instruction::RegWrite : Instruction::Write;
    return writePacket(out, capacity, id, static_cast<uint8_t>(instruction), parameters,
                       static_cast<uint8_t>(count + 1));
}

size_t writeAction(uint8_t* out, size_t capacity, uint8_t id) {
    return writePacket(out, capacity, id, static_cast<uint8_t>(Instruction::Action), nullptr, 0);
}

size_t writeSyncWrite(uint8_t* out, size_t capacity, uint8_t address, uint8_t length, const uint8_t* ids,
                      const uint8_t* data, uint8_t servos) {
    // Parameters: address, length, then per servo its ID and `length` bytes (e-Manual, "Sync Write").
    const size_t count = 2 + size_t{servos} * (size_t{length} + 1);
    if (length == 0 || servos == 0 || count > kMaxParameters || capacity < count + kPacketOverhead) return 0;
    uint8_t* parameters = out + 5;
    parameters[0] = address;
    parameters[1] = length;
    uint8_t* p = parameters + 2;
    for (uint8_t s = 0; s < servos; ++s) {
        *p++ = ids[s];
        for (uint8_t i = 0; i < length; ++i) *p++ = data[size_t{s} * length + i];
    }
    return writePacket(out, capacity, kBroadcastId, static_cast<uint8_t>(Instruction::SyncWrite), parameters,
                       static_cast<uint8_t>(count));
}

}  // namespace dynamixel
}  // namespace core
}  // namespace crawlerlab

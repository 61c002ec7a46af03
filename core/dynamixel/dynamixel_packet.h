// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Dynamixel Protocol 1.0, the servo bus of the laboratory crawler's AX-12s
// (ROBOTIS e-Manual, "Protocol 1.0"): instruction and status packets share one
// frame, 0xFF 0xFF ID LENGTH CODE PARAM... CHECKSUM, where CODE is the
// instruction (controller -> servo) or the error byte (servo -> controller),
// LENGTH = parameters + 2 and CHECKSUM = ~(ID + LENGTH + CODE + PARAMs), the low
// byte. Freestanding: the lab firmware and the simulated servos use it alike.
#include <stddef.h>
#include <stdint.h>

namespace crawlerlab {
namespace core {
namespace dynamixel {

const uint8_t kHeaderByte = 0xFF;
/** Every servo executes a packet sent to this ID, and none answers it (except PING). */
const uint8_t kBroadcastId = 0xFE;
/** The highest individual ID (0..253). */
const uint8_t kMaxId = 0xFD;
/** Bytes of a packet besides its parameters: two header bytes, ID, LENGTH, CODE, CHECKSUM. */
const uint8_t kPacketOverhead = 6;
/** The most parameters a LENGTH byte can announce (255 - 2). */
const uint8_t kMaxParameters = 253;

/** The instructions of Protocol 1.0 (e-Manual, "Instruction"). */
enum class Instruction : uint8_t {
    Ping = 0x01,
    Read = 0x02,
    Write = 0x03,
    RegWrite = 0x04,
    Action = 0x05,
    FactoryReset = 0x06,
    SyncWrite = 0x83,
};

/** The bits of a status packet's error byte (e-Manual, "Status Packet", "Error"); bit 7 is always 0. */
enum StatusError : uint8_t {
    ErrorInputVoltage = 0x01,  ///< the supply is outside the control table's voltage limits
    ErrorAngleLimit = 0x02,    ///< a goal position outside the CW..CCW angle limits
    ErrorOverheating = 0x04,   ///< the temperature is above the control table's limit
    ErrorRange = 0x08,         ///< an instruction's value is out of range
    ErrorChecksum = 0x10,      ///< the instruction packet's checksum was wrong
    ErrorOverload = 0x20,      ///< the load cannot be controlled with the set torque
    ErrorInstruction = 0x40,   ///< an undefined instruction, or ACTION without REG_WRITE
};
const uint8_t kStatusErrorBits = 0x7F;

/** The name of one error bit ("overload", ...), or null for a byte that is not exactly one known bit. */
const char* statusErrorName(uint8_t bit);

/** The checksum of a packet: ~(id + length + code + parameters), low byte. */
uint8_t checksum(uint8_t id, uint8_t length, uint8_t code, const uint8_t* parameters, uint8_t count);

/**
 * Writes one packet (instruction or status) into `out`: its size, or 0 when it does not fit or `count`
 * exceeds kMaxParameters.
 */
size_t writePacket(uint8_t* out, size_t capacity, uint8_t id, uint8_t code, const uint8_t* parameters, uint8_t count);

/** PING `id` (e-Manual example: FF FF 01 02 01 FB). */
size_t writePing(uint8_t* out, size_t capacity, uint8_t id);
/** READ `length` bytes of the control table from `address`. */
size_t writeRead(uint8_t* out, size_t capacity, uint8_t id, uint8_t address, uint8_t length);
/** WRITE (or, with `registered`, REG_WRITE) `count` bytes of `data` to the control table at `address`. */
size_t writeWrite(uint8_t* out, size_t capacity, uint8_t id, uint8_t address, const uint8_t* data, uint8_t count,
                  bool registered = false);
/** ACTION: the servos execute their REG_WRITE (to kBroadcastId: all of them at once). */
size_t writeAction(uint8_t* out, size_t capacity, uint8_t id = kBroadcastId);
/**
 * SYNC_WRITE `length` bytes at `address` to `servos` servos at once: `ids[i]` gets `data[i * length ...]`.
 * Sent to the broadcast ID, so nothing answers it.
 */
size_t writeSyncWrite(uint8_t* out, size_t capacity, uint8_t address, uint8_t length, const uint8_t* ids,
                      const uint8_t* data, uint8_t servos);

/** Little-endian 16-bit values, as the control table stores them. */
inline uint16_t word(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
inline void putWord(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}

}  // namespace dynamixel
}  // namespace core
}  // namespace crawlerlab

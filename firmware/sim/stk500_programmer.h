// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An STK500 (protocol version 1) in-system programmer wired to a chip's memories: what avrdude's `-c arduino`
// (and `-c stk500v1`) speak over a serial line, answered the way Atmel's application note AVR061 ("STK500
// Communication Protocol") specifies. Every command is a command byte, its parameters and Sync_CRC_EOP (0x20);
// every answer starts with Resp_STK_INSYNC (0x14) and ends with Resp_STK_OK (0x10), or is Resp_STK_NOSYNC (0x15)
// when the frame did not end in EOP. The pass-through UNIVERSAL command carries the MCU's own serial-programming
// instructions (the datasheets' "Serial Programming Instruction Set"): chip erase, fuses, lock bits, signature.
//
// It knows nothing of simavr: the virtual crawler (main.cpp) feeds it the bytes of its programmer terminal,
// holds the MCU in reset while it is in programming mode, and starts the programmed flash when it leaves.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crawlerlab {
namespace firmware {

/** The memories of the chip on the programmer's socket; erased memory reads 0xFF. */
struct ProgrammableChip {
    std::vector<uint8_t> flash;   ///< the whole program memory, byte addressed
    std::vector<uint8_t> eeprom;  ///< the whole EEPROM
    uint8_t signature[3] = {0xFF, 0xFF, 0xFF};
    uint8_t lowFuse = 0xFF, highFuse = 0xFF, extendedFuse = 0xFF, lockBits = 0xFF;
    /**
     * A worn flash cell for tests of a failed verify: the byte at this address reads back as 0x00 whatever was
     * written (a cell that lost its charge); -1 for a healthy chip.
     */
    long wornFlashByte = -1;
};

class Stk500Programmer {
public:
    explicit Stk500Programmer(ProgrammableChip& chip) : chip_(chip) {}

    /** Takes the bytes the host sent and returns the programmer's answers to every command they complete. */
    std::vector<uint8_t> receive(const uint8_t* data, size_t length);

    /** True while the host holds the target in programming mode (the MCU's RESET is low: it does not run). */
    bool programming() const { return programming_; }
    /**
     * True once after the host left programming mode: the MCU leaves reset and starts whatever its flash holds
     * from the reset vector (the new program, or the old one after a session that wrote nothing).
     */
    bool takeRelease();
    /** What the last session did, for the log: "wrote 9216 bytes of flash, fuses low 0xff high 0xc9". */
    std::string sessionSummary() const;

private:
    /** The length of the frame that starts the buffer (command, parameters, EOP); 0 while that is unknown. */
    size_t frameLength() const;
    void answer(const uint8_t* frame, size_t length, std::vector<uint8_t>& out);
    uint8_t universal(const uint8_t* instruction);
    void programPage(char memory, const uint8_t* data, size_t length);
    void readPage(char memory, size_t length, std::vector<uint8_t>& out) const;
    void erase();

    ProgrammableChip& chip_;
    std::vector<uint8_t> pending_;
    uint32_t address_ = 0;  ///< LOAD_ADDRESS: a word address for flash, a byte address for EEPROM
    bool programming_ = false;
    bool released_ = false;
    size_t flashWritten_ = 0, eepromWritten_ = 0;
    bool fusesWritten_ = false;
};

}  // namespace firmware
}  // namespace crawlerlab

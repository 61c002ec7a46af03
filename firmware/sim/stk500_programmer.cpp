// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/stk500_programmer.h"

#include <algorithm>
#include <cstdio>

namespace crawlerlab {
namespace firmware {

namespace {

// AVR061's constants.
const uint8_t kOk = 0x10, kFailed = 0x11, kUnknown = 0x12, kInSync = 0x14, kNoSync = 0x15, kEop = 0x20;
const uint8_t kGetSync = 0x30, kGetSignOn = 0x31, kSetParameter = 0x40, kGetParameter = 0x41, kSetDevice = 0x42,
              kSetDeviceExt = 0x45, kEnterProgmode = 0x50, kLeaveProgmode = 0x51, kChipErase = 0x52,
              kLoadAddress = 0x55, kUniversal = 0x56, kProgPage = 0x64, kReadPage = 0x74, kReadSign = 0x75;
// Parameters (GET_PARAMETER): the hardware and firmware versions of an STK500 whose firmware takes the four
// extended device parameters (version 1.18), a 5.0 V target and reference, no top card.
uint8_t parameter(uint8_t which, bool& known) {
    known = true;
    switch (which) {
    case 0x80: return 2;     // Parm_STK_HW_VER
    case 0x81: return 1;     // Parm_STK_SW_MAJOR
    case 0x82: return 18;    // Parm_STK_SW_MINOR
    case 0x84: return 50;    // Parm_STK_VTARGET, in 0.1 V
    case 0x85: return 50;    // Parm_STK_VADJUST
    case 0x86: return 1;     // Parm_STK_OSC_PSCALE
    case 0x87: return 0;     // Parm_STK_OSC_CMATCH
    case 0x89: return 2;     // Parm_STK_SCK_DURATION
    case 0x98: return 0xFF;  // Param_STK500_TOPCARD_DETECT: none
    default: known = false; return 0;
    }
}

}  // namespace

std::vector<uint8_t> Stk500Programmer::receive(const uint8_t* data, size_t length) {
    std::vector<uint8_t> out;
    pending_.insert(pending_.end(), data, data + length);
    while (!pending_.empty()) {
        const size_t n = frameLength();
        if (n == 0 || pending_.size() < n) break;
        if (pending_[n - 1] != kEop) {
            // Out of step with the host: say so and drop the byte, so that its next GET_SYNC finds the start.
            out.push_back(kNoSync);
            pending_.erase(pending_.begin());
            continue;
        }
        answer(pending_.data(), n, out);
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(n));
    }
    return out;
}

size_t Stk500Programmer::frameLength() const {
    const uint8_t* p = pending_.data();
    const size_t have = pending_.size();
    switch (p[0]) {
    case kGetParameter: return 3;
    case kSetParameter: return 4;
    case kLoadAddress: return 4;
    case kUniversal: return 6;
    case kSetDevice: return 22;
    // 'E', a count n (itself included) of the parameters that follow, n - 1 parameters, EOP.
    case kSetDeviceExt: return have < 2 ? 0 : 1 + std::max<size_t>(p[1], 1) + 1;
    // 'd' / 't', the length (high byte first), the memory ('F' flash, 'E' EEPROM), the data ('d' only), EOP.
    case kProgPage: return have < 3 ? 0 : 5 + (static_cast<size_t>(p[1]) << 8 | p[2]);
    case kReadPage: return 5;
    default: return 2;  // GET_SYNC, GET_SIGN_ON, ENTER/LEAVE_PROGMODE, CHIP_ERASE, READ_SIGN and unknown ones
    }
}

void Stk500Programmer::answer(const uint8_t* frame, size_t length, std::vector<uint8_t>& out) {
    const uint8_t command = frame[0];
    switch (command) {
    case kGetSync:
    case kSetParameter:
    case kSetDevice:
    case kSetDeviceExt: out.push_back(kInSync); break;
    case kGetSignOn:
        out.push_back(kInSync);
        for (const char c : std::string("AVR STK")) out.push_back(static_cast<uint8_t>(c));
        break;
    case kGetParameter: {
        bool known = false;
        const uint8_t value = parameter(frame[1], known);
        out.insert(out.end(), {kInSync, value});
        if (!known) {
            out.push_back(kFailed);
            return;
        }
        break;
    }
    case kEnterProgmode:
        if (!programming_) {
            programming_ = true;
            flashWritten_ = eepromWritten_ = 0;
            fusesWritten_ = false;
        }
        out.push_back(kInSync);
        break;
    case kLeaveProgmode:
        released_ = programming_;
        programming_ = false;
        out.push_back(kInSync);
        break;
    case kChipErase:
        erase();
        out.push_back(kInSync);
        break;
    case kLoadAddress:
        address_ = static_cast<uint32_t>(frame[1] | frame[2] << 8);
        out.push_back(kInSync);
        break;
    case kUniversal: out.insert(out.end(), {kInSync, universal(frame + 1)}); break;
    case kProgPage:
        if (!programming_) {
            out.insert(out.end(), {kInSync, kFailed});
            return;
        }
        programPage(static_cast<char>(frame[3]), frame + 4, length - 5);
        out.push_back(kInSync);
        break;
    case kReadPage:
        out.push_back(kInSync);
        readPage(static_cast<char>(frame[3]), static_cast<size_t>(frame[1]) << 8 | frame[2], out);
        break;
    case kReadSign: out.insert(out.end(), {kInSync, chip_.signature[0], chip_.signature[1], chip_.signature[2]}); break;
    default: out.push_back(kUnknown); return;
    }
    out.push_back(kOk);
}

uint8_t Stk500Programmer::universal(const uint8_t* in) {
    const uint8_t a = in[0], b = in[1], c = in[2], d = in[3];
    const uint32_t word = static_cast<uint32_t>(b << 8 | c);
    if (a == 0xAC && (b & 0xE0) == 0x80) {  // 1010 1100 100x xxxx: chip erase
        erase();
        return 0;
    }
    if (a == 0xAC && b == 0xA0) chip_.lowFuse = d, fusesWritten_ = true;
    if (a == 0xAC && b == 0xA8) chip_.highFuse = d, fusesWritten_ = true;
    if (a == 0xAC && b == 0xA4) chip_.extendedFuse = d, fusesWritten_ = true;
    if (a == 0xAC && (b & 0xE0) == 0xE0) chip_.lockBits = d;
    if (a == 0xAC) return d;
    if (a == 0x50 && b == 0x00) return chip_.lowFuse;
    if (a == 0x58 && b == 0x08) return chip_.highFuse;
    if (a == 0x50 && b == 0x08) return chip_.extendedFuse;
    if (a == 0x58 && b == 0x00) return chip_.lockBits;
    if (a == 0x30) return chip_.signature[std::min(c & 0x03, 2)];
    if ((a == 0x20 || a == 0x28) && word * 2 + 1 < chip_.flash.size()) {  // read program memory, low / high byte
        std::vector<uint8_t> byte;
        const uint32_t saved = address_;
        address_ = word;
        readPage('F', 2, byte);
        address_ = saved;
        return byte[a == 0x20 ? 0 : 1];
    }
    if (a == 0xA0 && word < chip_.eeprom.size()) return chip_.eeprom[word];
    if (a == 0xC0 && word < chip_.eeprom.size()) chip_.eeprom[word] = d;
    return 0;
}

void Stk500Programmer::programPage(char memory, const uint8_t* data, size_t length) {
    const bool flash = memory == 'F';
    std::vector<uint8_t>& target = flash ? chip_.flash : chip_.eeprom;
    const size_t start = flash ? size_t{address_} * 2 : address_;
    for (size_t i = 0; i < length && start + i < target.size(); ++i) {
        // Programming only clears bits of erased flash; EEPROM cells are erased and written byte by byte.
        target[start + i] = flash ? static_cast<uint8_t>(target[start + i] & data[i]) : data[i];
        if (flash && static_cast<long>(start + i) == chip_.wornFlashByte) target[start + i] = 0x00;
    }
    (flash ? flashWritten_ : eepromWritten_) += length;
}

void Stk500Programmer::readPage(char memory, size_t length, std::vector<uint8_t>& out) const {
    const bool flash = memory == 'F';
    const std::vector<uint8_t>& source = flash ? chip_.flash : chip_.eeprom;
    const size_t start = flash ? size_t{address_} * 2 : address_;
    for (size_t i = 0; i < length; ++i) out.push_back(start + i < source.size() ? source[start + i] : 0xFF);
}

void Stk500Programmer::erase() {
    std::fill(chip_.flash.begin(), chip_.flash.end(), 0xFF);
    if (chip_.wornFlashByte >= 0 && static_cast<size_t>(chip_.wornFlashByte) < chip_.flash.size())
        chip_.flash[static_cast<size_t>(chip_.wornFlashByte)] = 0x00;
    // EESAVE (high fuse bit 3, programmed = 0) keeps the EEPROM through a chip erase on both robots' MCUs.
    if (chip_.highFuse & 0x08) std::fill(chip_.eeprom.begin(), chip_.eeprom.end(), 0xFF);
    chip_.lockBits = 0xFF;
}

bool Stk500Programmer::takeRelease() {
    const bool taken = released_;
    released_ = false;
    return taken;
}

std::string Stk500Programmer::sessionSummary() const {
    char text[160];
    std::snprintf(text, sizeof text,
                  "wrote %zu bytes of flash and %zu of EEPROM; fuses low 0x%02x high 0x%02x "
                  "extended 0x%02x%s",
                  flashWritten_, eepromWritten_, chip_.lowFuse, chip_.highFuse, chip_.extendedFuse,
                  fusesWritten_ ? "" : " (not written)");
    return text;
}

}  // namespace firmware
}  // namespace crawlerlab

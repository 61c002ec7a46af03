// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Build options of the firmware. The grid size is chosen at build time
// (CMake: CRAWLERLAB_FIRMWARE_GRID, e.g. -DCRAWLER_GRID_ROWS=10): every table is a
// static array, so the linker's .bss figure is the RAM the robot needs.
#include <stdint.h>

#ifndef CRAWLER_GRID_ROWS
#define CRAWLER_GRID_ROWS 5
#endif
#ifndef CRAWLER_GRID_COLS
#define CRAWLER_GRID_COLS 5
#endif
// The board: 0 the prototype (ATmega32, hobby servos on PWM), 1 the laboratory crawler (ATmega644P, AX-12s on
// the servo bus). CMake sets it for the lab images and the lab's host library.
#ifndef CRAWLER_LAB_BOARD
#define CRAWLER_LAB_BOARD 0
#endif

// The CRC-32 frame check (docs/protocol.md, "Frame check"): 1 in every image. A build with 0 answers the Hello
// exactly as the firmware before the CRC-32 did, and so stands for old robots in the host's tests.
#ifndef CRAWLER_LINK_CRC32
#define CRAWLER_LINK_CRC32 1
#endif

namespace crawlerlab {
namespace firmware {

const uint8_t kRows = CRAWLER_GRID_ROWS;
const uint8_t kCols = CRAWLER_GRID_COLS;
const uint16_t kStates = kRows * kCols;
static_assert(kRows >= 2 && kCols >= 2 && kRows <= 10 && kCols <= 10, "grids from 2x2 to 10x10 fit the ATmega32");

const uint8_t kFirmwareMajor = 0, kFirmwareMinor = 4, kFirmwarePatch = 0;

const bool kLabBoard = CRAWLER_LAB_BOARD != 0;
const bool kLinkCrc32 = CRAWLER_LINK_CRC32 != 0;

/**
 * The payload limit announced in the hello. The prototype's is the protocol's minimum: with 2 KB of SRAM the
 * receive body, the transmit frame and the retry cache then cost 216 bytes, which leaves a 10x10 grid room for
 * its stack. The lab board's 4 KB take the protocol's maximum (fewer frames per table, docs/protocol.md).
 */
const uint8_t kLinkPayload = kLabBoard ? 128 : 64;

/**
 * How long one move of the servos takes before its encoder ticks are counted: a hobby servo turns
 * 60 degrees in about 0.15 s, and one grid step is at most 45 degrees of either joint (5 buckets over
 * 180 degrees), plus time for the body to settle.
 */
const uint16_t kMoveMs = 150;

/** Defaults (Q1.15): gamma 0.9, epsilon 0.1 as in the paper's experiments, alpha 0.5. */
const uint16_t kDefaultGamma = 29491;
const uint16_t kDefaultEpsilon = 3277;
const uint16_t kDefaultAlpha = 16384;

/** Seed of the exploration's random numbers (xoshiro128**, core/rng.h) at power-up; SetSeed changes it. */
const uint32_t kRandomSeed = 0x5EED;

}  // namespace firmware
}  // namespace crawlerlab

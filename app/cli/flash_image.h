// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A firmware image as avrdude would write it (Intel HEX, avrdude's `:i`), read to check it fits the chip before
// anything is written: an image for another MCU would run on the wrong pins and registers and do nothing.
#include <QByteArray>
#include <QString>
#include <optional>

namespace crawlerlab::cli {

/**
 * The flash contents of the Intel HEX file `path` (unwritten bytes 0xFF), or nothing with `error` saying what is
 * wrong (not a file, a bad record and its line, a checksum that does not add up, an image beyond 16 MB).
 */
std::optional<QByteArray> readIntelHex(const QString& path, QString* error);

/**
 * How many interrupt vectors the image's table starts with: avr-gcc's vector table on a chip with more than
 * 8 KB of flash is one `jmp` per vector, 21 on the ATmega32 and 31 on the ATmega644P.
 */
int avrVectorCount(const QByteArray& flash);

}  // namespace crawlerlab::cli

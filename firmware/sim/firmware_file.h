// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The firmware file the virtual crawler is given, checked before simavr reads it: simavr's own reader crashes on a
// folder and reports "Success" for an empty file.
#include <string>

namespace crawlerlab {
namespace firmware {

/** Why `path` is no firmware image simavr can load ("is a folder, not a firmware image"), empty when it is an ELF. */
std::string notAnElf(const std::string& path);

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The virtual crawler's serial lines: raw pseudo-terminals whose slave gets a symlink of the caller's choosing
// (the radio link, the programmer's line), removed however the process ends.
#include <string>

namespace crawlerlab {
namespace firmware {

/**
 * A raw, non-blocking pseudo-terminal pair; the slave's name gets a symlink at `link` (none when empty) and is
 * printed on stderr after `what`. A path that holds anything but a pseudo-terminal's link is refused, never
 * replaced. Returns the master, -1 on failure (with the reason printed).
 */
int openBridge(const std::string& link, const char* what, int& slave);

}  // namespace firmware
}  // namespace crawlerlab

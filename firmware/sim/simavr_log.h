// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// simavr's messages, kept off standard output: its default logger prints everything but errors there (the
// "Loaded 19038 .text at address 0x0" of every image it reads), ahead of what the program itself prints there.

namespace crawlerlab {
namespace firmware {

/**
 * From now on simavr's warnings and errors go to stderr, without the colour escapes simavr puts in them when
 * stderr is no terminal (a log file); its trace and debug lines (a read image's section sizes) are dropped.
 */
void sendSimavrMessagesToStderr();

}  // namespace firmware
}  // namespace crawlerlab

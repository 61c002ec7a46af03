// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/simavr_log.h"

#include <simavr/sim_avr.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdio>

namespace crawlerlab {
namespace firmware {

namespace {
// A message without its "ESC [ ... letter" sequences (simavr's FONT_RED and FONT_DEFAULT).
void writeWithoutEscapes(const char* text, FILE* to) {
    for (const char* c = text; *c; ++c) {
        if (*c != '\033' || c[1] != '[') {
            std::fputc(*c, to);
            continue;
        }
        c += 2;
        while (*c && !((*c >= 'A' && *c <= 'Z') || (*c >= 'a' && *c <= 'z'))) ++c;
        if (!*c) break;
    }
}

void toStderr(avr_t* avr, const int level, const char* format, va_list arguments) {
    // An MCU's messages up to its log level, as simavr's own logger; one without an MCU (the ELF reader's) up to
    // warnings.
    if (avr ? level > avr->log : level > LOG_WARNING) return;
    char text[1024];
    std::vsnprintf(text, sizeof text, format, arguments);
    if (isatty(STDERR_FILENO))
        std::fputs(text, stderr);
    else
        writeWithoutEscapes(text, stderr);
}
}  // namespace

void sendSimavrMessagesToStderr() {
    avr_global_logger_set(toStderr);
}

}  // namespace firmware
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "terminal_text.h"

namespace crawlerlab::cli {

namespace {
bool unsafe(char32_t c) {
    // C0 and DEL, C1, the line and paragraph separators, and the bidirectional embeddings, overrides and isolates.
    return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2066 && c <= 0x2069) || c == 0x200E || c == 0x200F || c == 0x061C;
}

QString escaped(const QString& text, bool keepLines) {
    QString out;
    bool changed = false;
    const QList<uint> characters = text.toUcs4();
    for (uint c : characters) {
        if (!unsafe(c) || (keepLines && (c == '\n' || c == '\t'))) {
            out += QString::fromUcs4(reinterpret_cast<const char32_t*>(&c), 1);
            continue;
        }
        changed = true;
        out += c < 0x100 ? QStringLiteral("\\x%1").arg(c, 2, 16, QLatin1Char('0'))
                         : QStringLiteral("\\u%1").arg(c, 4, 16, QLatin1Char('0'));
    }
    return changed ? out : text;
}
}  // namespace

QString displayText(const QString& text) {
    return escaped(text, false);
}

QString terminalText(const QString& text) {
    return escaped(text, true);
}

QString withArgumentsShown(QString message, const QStringList& arguments) {
    for (const QString& argument : arguments)
        if (argument.contains(QLatin1Char('\n')) || argument.contains(QLatin1Char('\t')))
            message.replace(argument, displayText(argument));
    return message;
}

}  // namespace crawlerlab::cli

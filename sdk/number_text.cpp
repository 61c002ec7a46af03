// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/number_text.h"

#include <charconv>
#include <cmath>

namespace crawlerlab {

namespace {
// std::to_chars without a precision gives the shortest text that round-trips in the value's own type, which is
// what makes a float's 0.4 print as 0.4. Fixed notation between 1e-5 and 1e16 keeps columns free of exponents.
template <typename Number>
QString shortest(Number value) {
    char text[64];
    const Number magnitude = std::fabs(value);
    const bool plain =
        std::isfinite(value) && (magnitude == 0 || (magnitude >= Number(1e-5) && magnitude < Number(1e16)));
    const std::to_chars_result written = plain
                                             ? std::to_chars(text, text + sizeof text, value, std::chars_format::fixed)
                                             : std::to_chars(text, text + sizeof text, value);
    return QString::fromLatin1(text, static_cast<qsizetype>(written.ptr - text));
}
}  // namespace

QString shortestText(double value) {
    return shortest(value);
}

QString shortestText(float value) {
    return shortest(value);
}

QJsonValue jsonNumber(float value) {
    return std::isfinite(value) ? QJsonValue(shortestText(value).toDouble()) : QJsonValue();
}

bool readDecimal(const QString& text, double* value) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v) || text != text.trimmed()) return false;
    *value = v;
    return true;
}

bool readWholeNumber(const QString& text, long long* value) {
    bool ok = false;
    const long long v = text.toLongLong(&ok, 10);
    if (!ok || text != text.trimmed()) return false;
    *value = v;
    return true;
}

}  // namespace crawlerlab

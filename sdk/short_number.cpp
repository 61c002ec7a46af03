// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/short_number.h"

#include <QLocale>
#include <cmath>

namespace crawlerlab {

namespace {
const NumberUnit kUnits[] = {{1e12, "T"}, {1e9, "G"}, {1e6, "M"}, {1e3, "k"}};
// From a thousand T on, the power of ten ("1e15"): "1000T" or "1000000G" are digits to count.
const double kExponentFrom = 1e15;

QLocale numberLocale() {
    // The language's decimal point ("9,06" in German), no thousands separator in a small cell or an axis label.
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale;
}

// "1M", not "1.00M": the digits that are not zeros.
QString digitsOf(const QLocale& locale, double shown, int decimals) {
    QString digits = locale.toString(shown, 'f', decimals);
    if (decimals > 0) {
        while (digits.endsWith(QLatin1Char('0'))) digits.chop(1);
        if (digits.endsWith(locale.decimalPoint())) digits.chop(locale.decimalPoint().size());
    }
    return digits;
}

// A mantissa and the power of ten, without "e+": "1.2e15", "-3.4e38". The mantissa is rounded first, so that
// 9.999e14 is "1e15" and not "10e14".
QString withExponent(const QLocale& locale, double value, int decimals) {
    int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
    const double scale = std::pow(10.0, decimals);
    double mantissa = std::round(value / std::pow(10.0, exponent) * scale) / scale;
    if (std::fabs(mantissa) >= 10) {
        ++exponent;
        mantissa = std::round(value / std::pow(10.0, exponent) * scale) / scale;
    }
    return digitsOf(locale, mantissa, decimals) + QLatin1Char('e') + QString::number(exponent);
}
}  // namespace

QString formatValue(double value, int decimals) {
    if (!std::isfinite(value)) return QStringLiteral("∞");
    const double magnitude = std::fabs(value);
    return numberLocale().toString(value, 'f', qMin(decimals, magnitude >= 1000 ? 0 : magnitude >= 100 ? 1 : 2));
}

NumberUnit numberUnit(double magnitude, double from) {
    if (!(magnitude < kExponentFrom)) return {0, ""};
    if (magnitude < from) return {};
    for (const NumberUnit& u : kUnits)
        if (magnitude >= u.unit) return u;
    return {};
}

QString shortNumber(double value, int significant) {
    const double magnitude = std::fabs(value);
    if (!std::isfinite(value) || magnitude < 1000) return formatValue(value);
    significant = qMax(1, significant);
    const QLocale locale = numberLocale();
    const NumberUnit u = numberUnit(magnitude);
    if (u.unit > 0) {
        const double scaled = value / u.unit;
        const int whole = static_cast<int>(std::floor(std::log10(std::fabs(scaled)))) + 1;
        const int decimals = qMax(0, significant - whole);
        const double rounded = std::round(scaled * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
        // 999.96k rounds to 1000k: that is 1M, said in the next unit (or with the exponent above the largest).
        if (std::fabs(rounded) < 1000) return digitsOf(locale, rounded, decimals) + QLatin1String(u.suffix);
        return shortNumber(std::copysign(1000 * u.unit, value), significant);
    }
    return withExponent(locale, value, qMin(2, significant - 1));
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Numbers as the window shows them, in the language's decimal point and without thousands separators: the value
// table's cells, the reward editor's triangles and the charts' axes write a large number the same way, in k, M, G
// and T ("12.3k", "190M", "950T") and beyond a thousand T with a power of ten ("1e15", "3.4e38"), never "10e14"
// or "1000000000G".
#include <QString>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/** The number as the table shows it: two decimals (at most `decimals`), fewer for large values; "∞" if infinite. */
CRAWLERLAB_SDK_EXPORT QString formatValue(double value, int decimals = 2);
/**
 * A large number in a few characters that still read as large: "12.3k", "190M", "-98.8M", "2.5G", "1.2e15", with
 * at most `significant` digits (at least 1). Below a thousand: formatValue()'s.
 */
CRAWLERLAB_SDK_EXPORT QString shortNumber(double value, int significant = 3);

/** A unit numbers as large as `magnitude` are written in: 1e3 ("k"), 1e6 ("M"), 1e9 ("G"), 1e12 ("T"). */
struct NumberUnit {
    double unit = 1;
    const char* suffix = "";
};
/**
 * The unit of shortNumber() for numbers up to `magnitude` (at least `from`: an axis to 20000 reads "20k", one to
 * 5000 "5000"); unit 1 below it, and unit 0 from a thousand T on, where a number is written with an exponent.
 */
CRAWLERLAB_SDK_EXPORT NumberUnit numberUnit(double magnitude, double from = 1000);

}  // namespace crawlerlab

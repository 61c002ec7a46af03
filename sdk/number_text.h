// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Numbers as the shortest text that reads back to the same value: a float reward 0.4 is "0.4", not
// "0.400000006" (its double widening) or "0.4" rounded from six digits of a large sum ("-1.03199e+06").
// Ordinary magnitudes are written without an exponent (100000, 0.001), very large or small ones with one
// (1e+30); NaN and infinities as nan, inf, -inf. Independent of the locale: always a decimal point.
#include <QJsonValue>
#include <QString>

#include "sdk/sdk_export.h"

namespace crawlerlab {

CRAWLERLAB_SDK_EXPORT QString shortestText(double value);
CRAWLERLAB_SDK_EXPORT QString shortestText(float value);
/**
 * A float as a JSON number: the double that the shortest text of the float reads as, so that the document says
 * 0.4 and not the 0.4000000059604645 of the float's exact widening; null for NaN and infinities, which JSON lacks.
 */
CRAWLERLAB_SDK_EXPORT QJsonValue jsonNumber(float value);

/**
 * The one reading of a number typed by a user (a command-line value, `--set key=value`, a robot parameter): the
 * whole text is a finite decimal number, nothing around it. QString::toDouble() alone would take " 0.5" or "0.5\n"
 * (a quoting slip), and integer readers with base 0 would take 0x10, which the docs never promise.
 */
CRAWLERLAB_SDK_EXPORT bool readDecimal(const QString& text, double* value);
/** As readDecimal(), for a whole decimal number ("7", "-3"; not " 7", "0x10" or "7.0"). */
CRAWLERLAB_SDK_EXPORT bool readWholeNumber(const QString& text, long long* value);

}  // namespace crawlerlab

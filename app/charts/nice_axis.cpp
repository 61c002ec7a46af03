// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/charts/nice_axis.h"

#include <QCategoryAxis>
#include <QLocale>
#include <algorithm>
#include <cmath>

#include "sdk/short_number.h"

namespace crawlerlab::charts {

namespace {
const double kLargestTick = 1e300;

// The smallest of 1, 2, 2.5, 5, 10 times a power of ten that is at least `rough`.
// 1, 2, 2.5 or 5 times a power of ten, at least `rough`; of counts only whole numbers (no 0.5 or 2.5 steps).
double niceStep(double rough, bool wholeNumbers) {
    if (wholeNumbers) rough = std::max(rough, 1.0);
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    for (double factor : {1.0, 2.0, 2.5, 5.0}) {
        const double step = factor * magnitude;
        if (wholeNumbers && step != std::floor(step)) continue;
        if (step >= rough * (1 - 1e-9)) return step;
    }
    return 10 * magnitude;
}
}  // namespace

AxisTicks niceTicks(double low, double high, int maxTicks, bool wholeNumbers) {
    maxTicks = std::max(2, maxTicks);
    if (!std::isfinite(low) || !std::isfinite(high)) low = 0, high = 1;
    if (low > high) std::swap(low, high);
    // Within a tenth of a double's range: the span, the padding and the rounded-out ends stay finite.
    low = std::max(low, -kLargestTick);
    high = std::min(high, kLargestTick);
    if (high - low <= std::fabs(high) * 1e-12 || high - low < 1e-300) {
        // A constant series (ε = 0.1 all along) gets a band around its value.
        const double pad = std::max(std::fabs(high) * 0.1, 0.01);
        low -= pad;
        high += pad;
    }
    // A range across zero has ticks on both sides of it: two intervals at least. With one, no step would do,
    // and the search below ended on a single tick "0" (an axis of no range, which kept the range it had).
    if (low < 0 && high > 0) maxTicks = std::max(maxTicks, 3);
    AxisTicks ticks;
    // The step that fits the range into maxTicks - 1 intervals once the ends are rounded outwards.
    double step = niceStep((high - low) / (maxTicks - 1), wholeNumbers);
    // Each round takes the next nice step up, so a few dozen rounds cover any range of doubles; counted all the
    // same, as a loop over floating-point numbers must be.
    for (int round = 0; round < 400 && std::ceil(high / step - 1e-9) - std::floor(low / step + 1e-9) > maxTicks - 1;
         ++round)
        step = niceStep(step * 1.01, wholeNumbers);
    const long long first = static_cast<long long>(std::floor(low / step + 1e-9));
    const long long last = static_cast<long long>(std::ceil(high / step - 1e-9));
    // Never more ticks than asked for, whatever the rounding did (each is a label to lay out).
    if (last - first > maxTicks) return niceTicks(0, 1, maxTicks, wholeNumbers);
    ticks.step = step;
    ticks.low = static_cast<double>(first) * step;
    ticks.high = static_cast<double>(last) * step;
    const double largest = std::max(std::fabs(ticks.low), std::fabs(ticks.high));
    for (long long i = first; i <= last; ++i) {
        const double value = static_cast<double>(i) * step;
        ticks.values.push_back(value);
        ticks.labels.append(tickLabel(value, step, largest));
    }
    return ticks;
}

QString tickLabel(double value, double step, double largestMagnitude) {
    // The units of the table's numbers (sdk/short_number.h), from 10 000 on: "5000" is still read at a glance,
    // "20000" less so; from a thousand T on, every label with its power of ten ("2.5e18"), as the table writes it.
    const NumberUnit u = numberUnit(largestMagnitude, 1e4);
    if (u.unit == 0) return value == 0 ? QStringLiteral("0") : shortNumber(value, 3);
    const double unit = u.unit;
    const QString suffix = QLatin1String(u.suffix);
    // As many decimals as the step has in that unit (2.5M needs one, 0.05 two).
    int decimals = 0;
    const double scaled = step / unit;
    while (decimals < 9 && std::fabs(scaled * std::pow(10.0, decimals) -
                                     std::round(scaled * std::pow(10.0, decimals))) > 1e-6 * std::pow(10.0, decimals))
        ++decimals;
    const double shown = value / unit;
    if (std::fabs(shown) < scaled * 1e-9) return QStringLiteral("0");  // not "0.0M" or "-0"
    // The language's decimal point, but no thousands separators: a tick reads "5000", not "5,000".
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(shown, 'f', decimals) + suffix;
}

void showTicks(QCategoryAxis* axis, const AxisTicks& ticks) {
    for (const QString& label : axis->categoriesLabels()) axis->remove(label);
    axis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    // Categories end on the ticks; the first one starts a step before the axis so its label is drawn too.
    axis->setStartValue(ticks.low - ticks.step);
    for (size_t i = 0; i < ticks.values.size(); ++i) axis->append(ticks.labels[static_cast<int>(i)], ticks.values[i]);
    axis->setRange(ticks.low, ticks.high);
}

}  // namespace crawlerlab::charts

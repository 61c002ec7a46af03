// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "divergence.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab::divergence {

bool onlineValuesUnbounded(const std::vector<core::Value>& values, const std::vector<core::Value>& rewards,
                           core::Value initialReward) {
    double largestReward = std::fabs(initialReward);
    for (core::Value r : rewards) largestReward = std::max(largestReward, double(std::fabs(r)));
    const double bound = 2.0 * double(values.size()) * largestReward;
    for (core::Value v : values)
        if (!std::isfinite(v) || std::fabs(v) > bound + 1) return true;
    return false;
}

int direction(const std::vector<core::Value>& values) {
    double highest = 0, lowest = 0;
    for (core::Value v : values) {
        if (!std::isfinite(v)) return 0;
        highest = std::max(highest, double(v));
        lowest = std::min(lowest, double(v));
    }
    return highest >= -lowest ? 1 : -1;
}

QString message(core::Value gamma, int direction, core::Value growth) {
    if (gamma < 1 || direction == 0)
        return QStringLiteral("values diverge: they are no longer finite numbers (γ = %1)").arg(double(gamma));
    // Up: a cycle pumps reward in. Down: every way on (the only way, or the random policy's) loses reward forever.
    const bool up = direction > 0;
    return QStringLiteral(
               "values diverge: γ = 1 and a cycle with %1 reward, so V %2 without bound "
               "(the last sweep changed it by up to %3); choose γ below 1")
        .arg(up ? QStringLiteral("positive") : QStringLiteral("negative"),
             up ? QStringLiteral("grows") : QStringLiteral("falls"))
        .arg(double(growth), 0, 'g', 3);
}

}  // namespace crawlerlab::divergence

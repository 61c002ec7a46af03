// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Value iteration at γ = 1 on a world with a cycle whose rewards add up to
// more than zero (the crawler's gait) has no fixed point: every sweep adds the
// cycle's average reward to V, forever. Floats do not overflow for a long time
// (V ≈ 15 000 after 20 000 online steps on preset:flat), they only lose the
// precision that tells the actions apart, so the run must be stopped on purpose.
#include <QString>
#include <vector>

#include "core/types.h"

namespace crawlerlab::divergence {

/**
 * Whether online V has left what any path can collect without a cycle of
 * positive (or, below, negative) total reward: with γ = 1 and no such cycle,
 * every |V(s)| is a sum along a path through each state at most once plus a
 * zero-sum cycle, so at most 2 · states · the largest |r(s,a)| (learned or
 * initial). Beyond that, at γ = 1, the values never come back.
 */
bool onlineValuesUnbounded(const std::vector<core::Value>& values, const std::vector<core::Value>& rewards,
                           core::Value initialReward);

/** Which way online values went: +1 up, -1 down, 0 when one is no longer a finite number. */
int direction(const std::vector<core::Value>& values);

/**
 * The run's last words, e.g. "values diverge: γ = 1 and a cycle with positive reward, so V grows
 * without bound (the last sweep changed it by up to 1); choose γ below 1". `direction` is +1 (grows),
 * -1 (falls) or 0 (no longer finite numbers); `growth` is the last sweep's residual.
 */
QString message(core::Value gamma, int direction, core::Value growth);

}  // namespace crawlerlab::divergence

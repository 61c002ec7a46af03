// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Value iteration and policy evaluation on a whole World, with the greedy
// policy and its cycle from the start: what `crawlerlab-cli solve` and
// `evaluate` print and what the value-table view shows.
#include <QJsonObject>
#include <vector>

#include "core/policy_cycle.h"
#include "core/value_iteration.h"
#include "sdk/world.h"

namespace crawlerlab {

struct CycleReport {
    core::PolicyCycle cycle{};
    std::vector<core::StateId> states;
    std::vector<int> actions;
};

struct PlanReport {
    std::vector<core::Value> values;       ///< rows*cols
    std::vector<core::ActionMask> policy;  ///< greedy actions with ties, rows*cols
    int sweeps = 0;
    core::Value residual = 0;
    core::Value span = 0;
    core::StopReason stop = core::StopReason::None;
    int32_t divergence = 0;  ///< diverging: +1 the values grow, -1 they fall, 0 they overflowed the float range
    CycleReport cycle;       ///< from the start, following the first tied action
};

/**
 * Solves (Backup::Optimal) or evaluates a policy on `world` until a stop reason (docs/cli.md, "When the sweeps
 * stop"). At γ = 1 the float sweeps' converged values are taken on in double precision until the residual is at
 * most θ: the sweeps and residual reported include those.
 */
CRAWLERLAB_SDK_EXPORT PlanReport planWorld(const World& world, const core::PlannerOptions& options);

/** The cycle of `policy` from `from`, with the world's intended rewards. */
CRAWLERLAB_SDK_EXPORT CycleReport cycleOf(const World& world, const core::ActionMask* policy, core::StateId from);

/**
 * The JSON of the command line (docs/cli.md): `values` (rows x cols, null for
 * walls), `policy` (action names, null where there is no action), `ties`
 * (every tied action), and `cycle` (states as [row, col], actions,
 * average_reward) or null.
 */
CRAWLERLAB_SDK_EXPORT QJsonObject policyJson(const World& world, const core::Value* values,
                                             const core::ActionMask* policy, const CycleReport& cycle);

/** policyJson() plus `sweeps`, `residual`, `span` and `stop`. */
CRAWLERLAB_SDK_EXPORT QJsonObject planJson(const World& world, const PlanReport& report);

}  // namespace crawlerlab

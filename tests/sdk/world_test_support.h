// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Shared helpers of the world-file tests: loading presets and test data,
// solving a world with core's planner, and following a greedy policy.
#include <gtest/gtest.h>

#include <QString>
#include <vector>

#include "core/deterministic_model.h"
#include "core/policy_cycle.h"
#include "core/value_iteration.h"
#include "sdk/world_file.h"

namespace crawlerlab {
namespace testing {

inline QString dataPath(const char* file) {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/data/worlds/") + QLatin1String(file);
}

/** The preset, or a test failure naming the load error. */
inline World preset(const char* name) {
    QString error;
    const std::optional<World> w = loadWorld(QStringLiteral("preset:") + QLatin1String(name), &error);
    EXPECT_TRUE(w.has_value()) << error.toStdString();
    return w ? *w : World::blank(1, 1);
}

/** A solved world: the planner's values and how it stopped. */
struct Solution {
    std::vector<core::Value> values;
    core::StopReason stop = core::StopReason::None;
    int sweeps = 0;

    core::Value at(const World& w, int row, int col) const { return values[static_cast<size_t>(w.stateAt(row, col))]; }
};

inline Solution solve(const World& w, core::PlannerOptions options) {
    Solution out;
    out.values.assign(static_cast<size_t>(w.stateCount()), 0);
    std::vector<core::Value> other(out.values.size(), 0);
    std::vector<uint8_t> marks(out.values.size(), 0);
    core::ValueIterationPlanner planner(w.view(), options, out.values.data(), other.data(), marks.data());
    out.stop = planner.run();
    out.sweeps = planner.sweeps();
    // The planner swaps its two buffers after every synchronous sweep.
    if (planner.values() != out.values.data()) out.values = other;
    return out;
}

inline core::PlannerOptions optimal(core::Value gamma, core::Value theta = 1e-6f,
                                    core::SweepMode mode = core::SweepMode::Synchronous) {
    core::PlannerOptions o;
    o.gamma = gamma;
    o.theta = theta;
    o.mode = mode;
    return o;
}

/** The greedy policy of `values` and the deterministic model (intended outcomes) it is followed through. */
struct GreedyWalk {
    std::vector<core::ActionMask> policy;
    std::vector<core::StateId> next;
    std::vector<core::Value> reward;
    core::DeterministicModel model;

    GreedyWalk(const World& w, const std::vector<core::Value>& values, core::Value gamma)
        : policy(static_cast<size_t>(w.stateCount())),
          next(policy.size() * core::kActionCount),
          reward(policy.size() * core::kActionCount) {
        const core::GridWorld g = w.view();
        core::greedyPolicy(g, values.data(), gamma, policy.data());
        core::buildDeterministicModel(g, next.data(), reward.data());
        model = {w.stateCount(), next.data(), reward.data()};
    }

    core::PolicyCycle cycleFrom(core::StateId s) const { return core::findPolicyCycle(model, policy.data(), s); }

    /** Steps from `s` until a state without an action (a terminal), or -1 after `limit` steps. */
    int stepsToEnd(core::StateId s, int limit = 10000) const {
        for (int steps = 0; steps <= limit; ++steps) {
            const int a = core::firstAction(policy[static_cast<size_t>(s)] & core::modelActions(model, s));
            if (a < 0) return steps;
            s = next[static_cast<size_t>(s) * core::kActionCount + static_cast<size_t>(a)];
        }
        return -1;
    }
};

}  // namespace testing
}  // namespace crawlerlab

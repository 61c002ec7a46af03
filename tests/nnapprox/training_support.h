// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A regression problem shared by the trainer and allocation tests: the network of a preset world trained
// towards that world's tabular optimal values v* (core's planner), so that the data are fixed.
#include <QString>
#include <string>
#include <vector>

#include "core/value_iteration.h"
#include "fitted_value_iteration.h"
#include "sdk/world.h"
#include "sdk/world_file.h"

namespace crawlerlab::testing {

inline World presetWorld(const char* name) {
    QString error;
    const std::optional<World> world = loadWorld(QString::fromUtf8(name), &error);
    if (!world) throw std::runtime_error(error.toStdString());
    return *world;
}

inline std::vector<core::Value> optimalValues(const World& world, core::Value gamma) {
    core::PlannerOptions options;
    options.gamma = gamma;
    options.theta = 1e-6f;
    std::vector<core::Value> first(world.stateCount(), 0), second(world.stateCount(), 0);
    core::ValueIterationPlanner planner(world.view(), options, first.data(), second.data(), nullptr);  // γ < 1
    while (planner.step() == core::StopReason::None) {
    }
    return std::vector<core::Value>(planner.values(), planner.values() + world.stateCount());
}

/** Epochs until the training error falls under `goal`; `limit` + 1 when it never does. */
inline int epochsToError(FittedValueIteration& fit, double goal, int limit) {
    for (int epoch = 1; epoch <= limit; ++epoch)
        if (fit.trainEpoch() < goal) return epoch;
    return limit + 1;
}

}  // namespace crawlerlab::testing

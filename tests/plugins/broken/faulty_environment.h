// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An environment that breaks the way a student's environment does: a 1 x 4 corridor (left and right, edges
// block, every move pays 1, no model) whose step() throws, goes off the grid, pays NaN or refuses an action it
// lists, after some good steps, or whose reset() starts off the grid. The plugin test-faulty-environment
// (faulty_environment_plugin.cpp) makes it from parameters; fault_cases.h has the messages.
#include <limits>
#include <stdexcept>

#include "sdk/plugin/environment.h"

namespace crawlerlab::testing {

enum class EnvironmentFault { StepThrows, NextOffGrid, NaNReward, RefusesListedAction, ResetOffGrid, ActionsThrow };

class FaultyEnvironment : public Environment {
public:
    FaultyEnvironment(EnvironmentFault fault, long long goodSteps) : fault_(fault), goodSteps_(goodSteps) {}

    QString name() const override { return QStringLiteral("Faulty corridor"); }
    int rows() const override { return 1; }
    int cols() const override { return kCells; }
    core::StateId reset() override { return fault_ == EnvironmentFault::ResetOffGrid ? -5 : 0; }
    core::ActionMask availableActions(core::StateId s) const override {
        if (fault_ == EnvironmentFault::ActionsThrow) throw std::runtime_error("student bug in availableActions()");
        core::ActionMask mask = 0;
        if (s > 0 && s < kCells) mask |= core::actionBit(core::Left);
        if (s >= 0 && s + 1 < kCells) mask |= core::actionBit(core::Right);
        return mask;
    }
    StepResult step(core::StateId s, int action) override {
        StepResult r;
        if (!core::hasAction(availableActions(s), action)) return r;
        r.next = action == core::Left ? s - 1 : s + 1;
        r.reward = 1;
        if (++steps_ <= goodSteps_) return r;
        switch (fault_) {
        case EnvironmentFault::StepThrows: throw std::runtime_error("student bug in step()");
        case EnvironmentFault::NextOffGrid: r.next = kCells; break;
        case EnvironmentFault::NaNReward: r.reward = std::numeric_limits<float>::quiet_NaN(); break;
        case EnvironmentFault::RefusesListedAction: r.next = core::kNoState; break;
        default: break;
        }
        return r;
    }
    void seed(uint32_t) override {}

private:
    static const int kCells = 4;
    EnvironmentFault fault_;
    long long goodSteps_;
    long long steps_ = 0;
};

inline EnvironmentFault environmentFaultNamed(const QString& name) {
    if (name == QLatin1String("next-off-grid")) return EnvironmentFault::NextOffGrid;
    if (name == QLatin1String("nan-reward")) return EnvironmentFault::NaNReward;
    if (name == QLatin1String("refuses-listed-action")) return EnvironmentFault::RefusesListedAction;
    if (name == QLatin1String("reset-off-grid")) return EnvironmentFault::ResetOffGrid;
    if (name == QLatin1String("actions-throw")) return EnvironmentFault::ActionsThrow;
    return EnvironmentFault::StepThrows;
}

}  // namespace crawlerlab::testing

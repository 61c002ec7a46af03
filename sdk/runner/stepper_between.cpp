// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The Stepper's plugin calls between two steps: the snapshot the views and measurements read, and what the
// GUI changes while a run goes on (parameters, learned tables, the world). Guarded like a step.
#include "sdk/runner/stepper.h"

namespace crawlerlab {

QString Stepper::checkSnapshot(const AgentSnapshot& s, const std::vector<core::ActionMask>& available) const {
    const size_t states = static_cast<size_t>(states_);
    const auto wrong = [&](const char* table, size_t size, const QString& expected) {
        return tr("%1: the snapshot of %2 has %3 entries in %4, expected %5")
            .arg(where(), agentName())
            .arg(size)
            .arg(QString::fromLatin1(table), expected);
    };
    if (s.values.size() != states) return wrong("values", s.values.size(), QString::number(states));
    if (s.policy.size() != states) return wrong("policy", s.policy.size(), QString::number(states));
    // The optional tables: none, or one entry per state (and action).
    const QString perAction = tr("0 or %1").arg(states * core::kActionCount);
    if (!s.q.empty() && s.q.size() != states * core::kActionCount) return wrong("q", s.q.size(), perAction);
    if (!s.rewards.empty() && s.rewards.size() != states * core::kActionCount)
        return wrong("rewards", s.rewards.size(), perAction);
    if (!s.visited.empty() && s.visited.size() != states)
        return wrong("visited", s.visited.size(), tr("0 or %1").arg(states));
    // A NaN or an infinity would reach every view and export as if it were a value (it did, with rc 0).
    const auto notFinite = [&](const char* table, const std::vector<core::Value>& entries, int perState) {
        for (size_t i = 0; i < entries.size(); ++i)
            if (!core::isFiniteValue(entries[i]))
                return tr("%1: the snapshot of %2 has %3 in %4 of %5%6")
                    .arg(where(), agentName(), QString::number(static_cast<double>(entries[i])),
                         QString::fromLatin1(table), stateName(static_cast<core::StateId>(i / perState)),
                         perState == 1 ? QString()
                                       : QStringLiteral(", ") +
                                             QString::fromLatin1(core::actionName(static_cast<int>(i % perState))));
        return QString();
    };
    for (const QString& problem : {notFinite("values", s.values, 1), notFinite("q", s.q, core::kActionCount),
                                   notFinite("rewards", s.rewards, core::kActionCount)})
        if (!problem.isEmpty()) return problem;
    // A greedy action the state does not have (into a wall, out of a terminal) would be drawn as an arrow and
    // followed by every cycle and evaluation measured from the snapshot.
    for (size_t i = 0; i < states; ++i) {
        const core::ActionMask foreign = s.policy[i] & static_cast<core::ActionMask>(~available[i]);
        if (foreign == 0) continue;
        const auto state = static_cast<core::StateId>(i);
        const QString actions = QString::fromLatin1(core::actionName(core::firstAction(foreign)));
        if (available[i] == 0)
            return tr("%1: the snapshot of %2 has %3 in its policy for %4, which has no action")
                .arg(where(), agentName(), actions, stateName(state));
        return tr("%1: the snapshot of %2 has %3 in its policy for %4, which has only %5")
            .arg(where(), agentName(), actions, stateName(state), actionList(available[i]));
    }
    return QString();
}

bool Stepper::snapshot(AgentSnapshot& out) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    if (states_ == 0) {
        out = AgentSnapshot();
        return failBetween(tr("%1: the run has not begun").arg(where()), nullptr);
    }
    try {
        calling(true, "snapshot");
        out = agent_->snapshot();
        std::vector<core::ActionMask> available(static_cast<size_t>(states_));
        calling(false, "availableActions");
        for (core::StateId state = 0; state < states_; ++state)
            available[state] = environment_->availableActions(state);
        const QString problem = checkSnapshot(out, available);
        if (problem.isEmpty()) return true;
        failure_ = problem;
    } catch (...) {
        failure_ = messageOfCurrentException();
    }
    // Views index the tables by state: a snapshot that does not fit is never handed on.
    out = AgentSnapshot();
    return false;
}

bool Stepper::setParameters(const ParameterSet& parameters, QString* error) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    try {
        calling(true, "setParameters");
        return agent_->setParameters(parameters, error);
    } catch (...) {
        return failBetween(messageOfCurrentException(), error);
    }
}

bool Stepper::restore(const AgentSnapshot& snapshot, QString* error) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    try {
        calling(true, "restore");
        return agent_->restore(snapshot, error);
    } catch (...) {
        return failBetween(messageOfCurrentException(), error);
    }
}

bool Stepper::resetAgent(QString* error) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    try {
        calling(false, "model");
        const EnvironmentInfo info = EnvironmentInfo::of(*environment_);
        calling(true, "reset");
        return agent_->reset(info, error);
    } catch (...) {
        return failBetween(messageOfCurrentException(), error);
    }
}

bool Stepper::replaceModel(const World& world, QString* error) {
    const plugin_calls::LeaveAtEnd leave(marks_);
    try {
        calling(false, "replaceModel");
        if (!environment_->replaceModel(world, error)) return false;
        calling(false, "rows");
        const int rows = environment_->rows();
        calling(false, "cols");
        const int cols = environment_->cols();
        // A new size is a new run (the agent's tables are per state): the episode starts over.
        if (rows * cols != states_ || cols != cols_) {
            if (rows <= 0 || cols <= 0 || static_cast<long long>(rows) * cols > (1 << 26))
                return failBetween(
                    tr("%1: %2 has a grid of %3 x %4 states").arg(where(), environmentName()).arg(rows).arg(cols),
                    error);
            states_ = rows * cols;
            cols_ = cols;
            if (!startEpisode()) return failBetween(failure_, error);
        }
        return true;
    } catch (...) {
        return failBetween(messageOfCurrentException(), error);
    }
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The robot panel's tables: the downloaded R and V shown in the value table (greedy on R + γV on the robot's
// grid), kept up to date by telemetry, and uploaded back to the robot.
#include <QTime>
#include <algorithm>
#include <cmath>

#include "app/gui/robot/counter_chart.h"
#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/virtual_robot.h"
#include "app/gui/run/value_table_view.h"
#include "core/bellman.h"

namespace crawlerlab::gui {

namespace proto = robot::proto;

void RobotPanel::onTelemetry(const std::vector<proto::StepReport>& steps) {
    telemetrySteps_ += static_cast<long long>(steps.size());
    // The frames of one poll arrived within its quarter second: one point per step, the last at now.
    const double now = clock_.elapsed() / 1000.0;
    const double spacing = 0.25 / static_cast<double>(steps.size());
    const int states = robotWorld_.rows * robotWorld_.cols;
    // A robot with the exploration rules stores the running mean of a pair's counts, and rewrites untried pairs
    // when its reward range grows: the panel cannot follow that from one step's count, so its R waits for the
    // next download (or "Download R and V every refresh").
    const bool runningMean = (monitor_.info().capabilities & proto::CapExploration) != 0;
    const bool learnsR =
        !runningMean && (!monitor_.hasStatus() ||
                         monitor_.status().algorithm == static_cast<uint8_t>(proto::Algorithm::ValueIteration));
    for (size_t i = 0; i < steps.size(); ++i) {
        const proto::StepReport& step = steps[i];
        chart_->addPoint(now - spacing * static_cast<double>(steps.size() - 1 - i), step.counter);
        // Algorithm 1 as the paper's robot stores the count it just measured as R(s, a) (line 12): the shown R
        // follows it.
        if (hasRobotTables_ && learnsR && step.state < states && step.action < core::kActionCount)
            robotWorld_.rewards[static_cast<size_t>(step.state) * core::kActionCount + step.action] = step.reward;
    }
    if (hasRobotTables_ && showingTables_) paintRobotTables(steps.back().nextState, steps.back().step + 1);
    updateStatus();
    // A lost frame (a gap in the telemetry's sequence numbers: radio noise, or a robot faster than the port is
    // read) leaves a reward the panel never saw: the tables are downloaded again rather than shown wrong.
    const uint64_t lost = monitor_.stats().telemetryLost;
    if (lost > telemetryLostSeen_ && hasRobotTables_) {
        message_->setText(tr("%n telemetry frame(s) lost: downloading R and V again", nullptr,
                             static_cast<int>(lost - telemetryLostSeen_)));
        monitor_.downloadTables();
    }
    telemetryLostSeen_ = lost;
}

void RobotPanel::uploadRewards() {
    const proto::HelloInfo& h = monitor_.info();
    const World* world = worldSource_ ? worldSource_() : nullptr;
    if (!monitor_.isConnected() || !world || world->rows != h.rows || world->cols != h.cols) {
        message_->setText(
            tr("Upload R needs a connected robot and a world of its grid (%1x%2)").arg(h.rows).arg(h.cols));
        return;
    }
    std::vector<int16_t> rewards;
    for (core::Value r : world->rewards)
        rewards.push_back(static_cast<int16_t>(std::clamp<long>(std::lround(r), INT16_MIN, INT16_MAX)));
    monitor_.uploadTables(rewards, {});
}

void RobotPanel::uploadValues() {
    const proto::HelloInfo& h = monitor_.info();
    const std::vector<double> values = valueSource_ ? valueSource_() : std::vector<double>();
    if (!monitor_.isConnected() || values.empty() || values.size() != static_cast<size_t>(h.rows * h.cols)) {
        message_->setText(
            tr("Upload V needs a connected robot and values of its grid (%1x%2)").arg(h.rows).arg(h.cols));
        return;
    }
    monitor_.uploadTables({}, values);
}

void RobotPanel::showTables() {
    const proto::HelloInfo& h = monitor_.info();
    const int states = h.rows * h.cols;
    const std::vector<int16_t>& r = monitor_.rewards();
    const std::vector<double>& v = monitor_.values();
    if (states <= 0 || r.size() != static_cast<size_t>(states * core::kActionCount) ||
        v.size() != static_cast<size_t>(states))
        return;
    // The robot's grid with blocked edges and its learned R (encoder counts): the policy is greedy on R + γV.
    robotWorld_ = World::blank(h.rows, h.cols);
    robotWorld_.name = tr("Robot");
    robotWorld_.edges = core::EdgeRule::Block;
    // The S is where the robot starts, the middle of its grid (the firmware's start cell, where it stands after a
    // reset); the amber frame is where it is now.
    robotWorld_.start = (h.rows / 2) * h.cols + h.cols / 2;
    for (size_t i = 0; i < r.size(); ++i) robotWorld_.rewards[i] = r[i];
    robotValues_ = v;
    hasRobotTables_ = true;
    // The table is the robot's now, not the run's: the banner says so, with where and when.
    const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
    const QString port = wantedPort_.isEmpty() ? currentPort() : wantedPort_;
    // The virtual robot's terminal is a private temporary path: it is named as what it is.
    const bool virtualOne = !virtualRobot_->port().isEmpty() && port == virtualRobot_->port();
    const QString where = virtualOne ? tr("the virtual robot on %1").arg(virtualSurface_) : port;
    tableSource_ =
        tr("the robot's R and V from %1 (firmware %2), downloaded at %3").arg(where, firmwareVersion(), time);
    if (valueTable_)
        valueTable_->setSourceBanner(
            // Short, for a table beside the docks: the setup panel's note says it in a sentence.
            tr("R, V from %2 · firmware %3 · %1").arg(time, where, firmwareVersion()));
    showingTables_ = true;
    emit showingRobotTablesChanged(true);
    if (monitor_.hasStatus())
        paintRobotTables(monitor_.status().state, monitor_.status().steps);
    else
        paintRobotTables(0, 0);
}

void RobotPanel::paintRobotTables(int state, long long steps) {
    const int states = robotWorld_.rows * robotWorld_.cols;
    const double gamma = monitor_.hasStatus() ? monitor_.status().gamma / 32768.0 : gamma_->value();
    RunSnapshot snapshot;
    snapshot.agent.values.assign(robotValues_.begin(), robotValues_.end());
    snapshot.agent.rewards.assign(robotWorld_.rewards.begin(), robotWorld_.rewards.end());
    snapshot.agent.policy.assign(states, 0);
    const core::GridWorld view = robotWorld_.view();
    core::greedyPolicy(view, snapshot.agent.values.data(), gamma, snapshot.agent.policy.data());
    snapshot.state = state >= 0 && state < states ? state : 0;
    snapshot.steps = steps;
    if (valueTable_) valueTable_->showSnapshot(snapshot, &robotWorld_, robotWorld_.rows, robotWorld_.cols);
}

}  // namespace crawlerlab::gui

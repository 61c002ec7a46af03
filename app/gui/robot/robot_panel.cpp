// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/robot_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "app/gui/robot/counter_chart.h"
#include "app/gui/robot/servo_view.h"
#include "app/gui/run/value_table_view.h"
#include "core/bellman.h"

namespace crawlerlab::gui {

namespace proto = robot::proto;

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);

    auto* connection = new QGroupBox(tr("Connection"), this);
    auto* form = new QFormLayout(connection);
    port_ = new QComboBox(connection);
    port_->setEditable(true);
    port_->setToolTip(tr("A serial port, or any path such as the virtual crawler's pseudo-terminal"));
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) port_->addItem(info.systemLocation());
    baud_ = new QComboBox(connection);
    for (int rate : {9600, 19200, 38400, 57600, 115200}) baud_->addItem(QString::number(rate), rate);
    baud_->setCurrentIndex(1);
    connect_ = new QPushButton(tr("Connect"), connection);
    disconnect_ = new QPushButton(tr("Disconnect"), connection);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    connection_ = new QLabel(connection);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Baud"), baud_);
    form->addRow(buttons);
    form->addRow(connection_);
    layout->addWidget(connection);

    commands_ = new QGroupBox(tr("Robot"), this);
    auto* grid = new QGridLayout(commands_);
    auto button = [this](const QString& text, int row, int col, auto slot) {
        auto* b = new QPushButton(text, commands_);
        static_cast<QGridLayout*>(commands_->layout())->addWidget(b, row, col);
        connect(b, &QPushButton::clicked, this, slot);
        return b;
    };
    button(tr("Start walking"), 0, 0, [this] { monitor_.startWalking(); });
    button(tr("Stop walking"), 0, 1, [this] { monitor_.stopWalking(); });
    button(tr("Download R and V"), 1, 0, [this] { downloadTables(); });
    button(tr("Read counter"), 1, 1, [this] { monitor_.readCounter(); });
    button(tr("Upload R"), 2, 0, [this] { uploadRewards(); });
    button(tr("Upload V"), 2, 1, [this] { uploadValues(); });
    button(tr("Reset learning"), 3, 0, [this] { monitor_.resetLearning(); });
    button(tr("Reset counter"), 3, 1, [this] { monitor_.resetCounter(); });
    button(tr("Save to EEPROM"), 3, 2, [this] { monitor_.saveToEeprom(); });
    // A parameter in [0, 1] and its Set button on one row.
    auto parameter = [this, grid, &button](const QString& name, double value, int row, auto set) {
        auto* box = new QDoubleSpinBox(commands_);
        box->setRange(0, 1);
        box->setDecimals(3);
        box->setSingleStep(0.05);
        box->setValue(value);
        grid->addWidget(new QLabel(name, commands_), row, 0);
        grid->addWidget(box, row, 1);
        button(tr("Set %1").arg(name), row, 2, [this, box, set] { (monitor_.*set)(box->value()); });
        return box;
    };
    gamma_ = parameter(tr("γ"), 0.9, 4, &robot::RobotMonitor::setGamma);
    epsilon_ = parameter(tr("ε"), 0.1, 5, &robot::RobotMonitor::setEpsilon);
    alpha_ = parameter(tr("α"), 0.5, 6, &robot::RobotMonitor::setAlpha);
    alpha_->setToolTip(tr("The learning rate of the robot's Q-learning"));
    algorithm_ = new QComboBox(commands_);
    algorithm_->addItem(tr("Value iteration"), static_cast<int>(proto::Algorithm::ValueIteration));
    algorithm_->addItem(tr("Q-learning"), static_cast<int>(proto::Algorithm::QLearning));
    grid->addWidget(new QLabel(tr("Algorithm"), commands_), 7, 0);
    grid->addWidget(algorithm_, 7, 1);
    button(tr("Set"), 7, 2,
           [this] { monitor_.setAlgorithm(static_cast<proto::Algorithm>(algorithm_->currentData().toInt())); });
    exploration_ = new QComboBox(commands_);
    exploration_->addItem(tr("Counter rule"), static_cast<int>(proto::Exploration::Counter));
    exploration_->addItem(tr("ε-greedy"), static_cast<int>(proto::Exploration::EpsilonGreedy));
    exploration_->setToolTip(
        tr("Counter rule: tries the moves it knows least, with a bonus in units of the "
           "rewards seen so far (the default after a reset); ε-greedy: the paper's rule"));
    grid->addWidget(new QLabel(tr("Exploration"), commands_), 8, 0);
    grid->addWidget(exploration_, 8, 1);
    button(tr("Set"), 8, 2, [this] { setExplorationOnRobot(); });
    seed_ = new QSpinBox(commands_);
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setValue(1);
    seed_->setToolTip(tr("The seed of the robot's exploration: different seeds give different runs"));
    grid->addWidget(new QLabel(tr("Seed"), commands_), 9, 0);
    grid->addWidget(seed_, 9, 1);
    button(tr("Set seed"), 9, 2, [this] { monitor_.setSeed(static_cast<uint32_t>(seed_->value())); });
    telemetry_ = new QCheckBox(tr("Telemetry: every step"), commands_);
    telemetry_->setToolTip(tr("The robot reports each step: the chart of c and the shown R follow it live"));
    telemetry_->setChecked(true);
    grid->addWidget(telemetry_, 10, 0, 1, 3);
    autoDownload_ = new QCheckBox(tr("Download R and V every refresh"), commands_);
    autoDownload_->setToolTip(tr("Keeps the value table on the robot's current V and R"));
    grid->addWidget(autoDownload_, 11, 0, 1, 3);
    layout->addWidget(commands_);

    servos_ = new ServoView(this);
    servos_->hide();
    layout->addWidget(servos_);

    status_ = new QLabel(this);
    status_->setWordWrap(true);
    statistics_ = new QLabel(this);
    statistics_->setWordWrap(true);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    layout->addWidget(status_);
    layout->addWidget(statistics_);
    layout->addWidget(message_);
    chart_ = new CounterChart(this);
    layout->addWidget(chart_, 1);

    connect(connect_, &QPushButton::clicked, this, &RobotPanel::connectToPort);
    connect(disconnect_, &QPushButton::clicked, this, &RobotPanel::disconnectFromPort);
    connect(&monitor_, &robot::RobotMonitor::connectionChanged, this, &RobotPanel::updateConnection);
    connect(&monitor_, &robot::RobotMonitor::statusUpdated, this, &RobotPanel::updateStatus);
    connect(&monitor_, &robot::RobotMonitor::counterUpdated, this, [this](int counter) {
        addCounterPoint(counter);
        updateStatus();
    });
    connect(&monitor_, &robot::RobotMonitor::telemetryReceived, this, &RobotPanel::onTelemetry);
    connect(telemetry_, &QCheckBox::toggled, this, [this](bool on) {
        if (monitor_.isConnected()) monitor_.setTelemetry(on);
    });
    connect(&monitor_, &robot::RobotMonitor::statsUpdated, this, &RobotPanel::updateStatistics);
    connect(&monitor_, &robot::RobotMonitor::servosUpdated, this,
            [this] { servos_->showStatus(monitor_.servoStatus()); });
    connect(&monitor_, &robot::RobotMonitor::servoFaultReported, this, &RobotPanel::onServoFault);
    connect(&monitor_, &robot::RobotMonitor::tablesDownloaded, this, &RobotPanel::showTables);
    connect(&monitor_, &robot::RobotMonitor::commandDone, this, [this](const QString& text) {
        message_->setText(text);
        emit message(text);
    });
    connect(&monitor_, &robot::RobotMonitor::commandFailed, this, [this](const QString& text) {
        message_->setText(text);
        emit message(text);
    });
    refreshTimer_.setInterval(2000);
    connect(&refreshTimer_, &QTimer::timeout, this, &RobotPanel::onTick);
    refreshTimer_.start();
    telemetryTimer_.setInterval(250);
    connect(&telemetryTimer_, &QTimer::timeout, this, [this] {
        if (monitor_.isConnected() && telemetry_->isChecked() && monitor_.pending() == 0) monitor_.pollTelemetry();
    });
    telemetryTimer_.start();
    clock_.start();
    updateConnection(false);
}

void RobotPanel::setRefreshInterval(int ms) {
    if (ms <= 0) {
        refreshTimer_.stop();
        return;
    }
    refreshTimer_.start(ms);
}

QString RobotPanel::statusLine() const {
    if (!monitor_.isConnected()) return tr("disconnected");
    const proto::HelloInfo& h = monitor_.info();
    const QString line =
        tr("connected: firmware %1.%2, %3x%4").arg(h.firmwareMajor).arg(h.firmwareMinor).arg(h.rows).arg(h.cols);
    if (h.robotKind == static_cast<uint8_t>(proto::RobotKind::Lab)) return tr("%1, lab robot").arg(line);
    return line;
}

QString RobotPanel::statisticsText() const {
    const robot::LinkStats& s = monitor_.stats();
    return tr("Link: frames good %1, bad %2, retried %3; %4 bytes/s")
        .arg(s.framesGood)
        .arg(s.framesBad)
        .arg(s.framesRetried)
        .arg(s.bytesPerSecond(), 0, 'f', 0);
}

void RobotPanel::connectToPort() {
    const QString port = port_->currentText().trimmed();
    if (port.isEmpty()) {
        message_->setText(tr("Choose a port or type a path"));
        return;
    }
    wantedPort_ = port;
    wantedBaud_ = baud_->currentData().toInt();
    chart_->clear();
    clock_.restart();
    message_->setText(tr("Connecting to %1…").arg(port));
    monitor_.connectTo(wantedPort_, wantedBaud_);
}

void RobotPanel::onTick() {
    // Status and counter (and the tables, if asked) every two seconds; a lost link is opened again.
    // Skipped while commands are queued, so a slow radio never piles up work.
    if (monitor_.pending() > 0) return;
    if (monitor_.isConnected()) {
        monitor_.refresh();
        if (autoDownload_->isChecked()) monitor_.downloadTables();
    } else if (!wantedPort_.isEmpty()) {
        monitor_.connectTo(wantedPort_, wantedBaud_);
    }
}

void RobotPanel::addCounterPoint(int counter) {
    chart_->addPoint(clock_.elapsed() / 1000.0, counter);
}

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
    if (hasRobotTables_) paintRobotTables(steps.back().nextState, steps.back().step + 1);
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

void RobotPanel::onServoFault() {
    const robot::ServoStatus& s = monitor_.servoStatus();
    const QString text = tr("Servo fault: %1; the move is not learned from")
                             .arg(ServoView::describeFault(s.lastFault, s.lastFaultServo, s.lastFaultError));
    message_->setText(text);
    emit message(text);
}

void RobotPanel::disconnectFromPort() {
    wantedPort_.clear();
    monitor_.disconnectFrom();
}

void RobotPanel::downloadTables() {
    monitor_.downloadTables();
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

void RobotPanel::setExplorationOnRobot() {
    const auto rule = static_cast<proto::Exploration>(exploration_->currentData().toInt());
    if (rule == proto::Exploration::Counter && !(monitor_.info().capabilities & proto::CapExploration)) {
        message_->setText(
            tr("This robot has no counter rule (its firmware does not announce it): it explores "
               "ε-greedily"));
        return;
    }
    monitor_.setExploration(rule);
}

void RobotPanel::updateConnection(bool connected) {
    connection_->setText(statusLine());
    connect_->setEnabled(!connected);
    disconnect_->setEnabled(connected || !wantedPort_.isEmpty());
    commands_->setEnabled(connected);
    if (!connected) status_->clear();
    // The servos stay shown (greyed with the panel's other robot commands) while a lost lab robot is reconnected.
    // The monitor's refresh after the Hello reads them.
    if (connected) {
        servos_->setVisible(monitor_.hasServoBus());
        servos_->clear();
    }
    servos_->setEnabled(connected);
    // A robot that was switched off (or a virtual crawler started again) has forgotten the telemetry switch.
    if (connected && telemetry_->isChecked()) monitor_.setTelemetry(true);
    updateStatistics();
}

void RobotPanel::updateStatus() {
    connection_->setText(statusLine());
    if (!monitor_.hasStatus()) return;
    const proto::StatusInfo& s = monitor_.status();
    const QString algorithm =
        s.algorithm == static_cast<uint8_t>(proto::Algorithm::QLearning) ? tr("Q-learning") : tr("value iteration");
    const QString exploration = (s.mode & proto::ModeCounterExploration) ? tr("counter rule") : tr("ε-greedy");
    status_->setText(tr("%1, %2, %9; γ %3, ε %4, α %5; steps %6, state %7; counter c = %8")
                         .arg((s.mode & proto::ModeWalking) ? tr("walking") : tr("standing"), algorithm)
                         .arg(s.gamma / 32768.0, 0, 'f', 3)
                         .arg(s.epsilon / 32768.0, 0, 'f', 3)
                         .arg(s.alpha / 32768.0, 0, 'f', 3)
                         .arg(s.steps)
                         .arg(s.state)
                         .arg(monitor_.counter())
                         .arg(exploration));
}

void RobotPanel::updateStatistics() {
    statistics_->setText(statisticsText());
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
    for (size_t i = 0; i < r.size(); ++i) robotWorld_.rewards[i] = r[i];
    robotValues_ = v;
    hasRobotTables_ = true;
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
    robotWorld_.start = snapshot.state;
    if (valueTable_) valueTable_->showSnapshot(snapshot, &robotWorld_, robotWorld_.rows, robotWorld_.cols);
}

}  // namespace crawlerlab::gui

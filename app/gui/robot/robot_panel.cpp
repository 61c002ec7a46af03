// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/robot/robot_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "app/gui/robot/counter_chart.h"
#include "app/gui/robot/servo_view.h"
#include "app/gui/robot/virtual_robot.h"
#include "app/gui/run/decimal_spin_box.h"
#include "app/gui/run/value_table_view.h"
#include "core/bellman.h"

namespace crawlerlab::gui {

namespace proto = robot::proto;

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    virtualRobot_ = new VirtualRobot(this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildConnection());
    layout->addWidget(buildCommands());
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
        // The retries at a port that does not answer fail the same way every two seconds: the window is told
        // once, so what the teacher does next is not overwritten by an old failure. The panel keeps saying it.
        if (text == lastFailure_) return;
        lastFailure_ = text;
        emit message(text);
    });
    connect(&monitor_, &robot::RobotMonitor::connectionChanged, this, [this](bool connected) {
        if (connected) lastFailure_.clear();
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

QWidget* RobotPanel::buildConnection() {
    auto* connection = new QGroupBox(tr("Connection"), this);
    auto* form = new QFormLayout(connection);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    port_ = new QComboBox(connection);
    port_->setObjectName(QStringLiteral("portBox"));
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    port_->setMinimumContentsLength(14);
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
    connection_->setWordWrap(true);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Baud"), baud_);
    form->addRow(buttons);
    form->addRow(connection_);
    // The virtual crawler of this build, on a terminal of its own: no terminal window needed.
    surface_ = new QComboBox(connection);
    surface_->setObjectName(QStringLiteral("virtualSurface"));
    surface_->addItem(tr("carpet"), QStringLiteral("carpet"));
    surface_->addItem(tr("slippery table"), QStringLiteral("table"));
    surface_->addItem(tr("snow"), QStringLiteral("snow"));
    speed_ = new QComboBox(connection);
    speed_->setObjectName(QStringLiteral("virtualSpeed"));
    speed_->addItem(tr("real time"), int(VirtualRobot::Speed::RealTime));
    speed_->addItem(tr("as fast as it runs"), int(VirtualRobot::Speed::Fast));
    startVirtual_ = new QPushButton(tr("Start virtual robot"), connection);
    startVirtual_->setToolTip(
        tr("Starts crawlerlab-vcrawler (the robot's firmware in a simulated crawler) and "
           "connects to it; Disconnect stops it"));
    form->addRow(tr("Surface"), surface_);
    form->addRow(tr("Speed"), speed_);
    form->addRow(startVirtual_);
    connect(startVirtual_, &QPushButton::clicked, this, &RobotPanel::startVirtualRobot);
    connect(virtualRobot_, &VirtualRobot::started, this, [this](const QString& port) {
        virtualPort_ = port;
        port_->setEditText(port);
        connectToPort();
    });
    connect(virtualRobot_, &VirtualRobot::failed, this, [this](const QString& why) {
        // Its terminal went with it: trying that port every 2 s (as for a robot switched off) would never connect.
        const bool itsPort = !wantedPort_.isEmpty() && wantedPort_ == virtualPort_;
        if (itsPort) {
            wantedPort_.clear();
            monitor_.disconnectFrom();
        }
        message_->setText(itsPort ? tr("Virtual robot: %1; its port is gone with it: start it again").arg(why)
                                  : tr("Virtual robot: %1").arg(why));
        emit message(message_->text());
        updateConnection(monitor_.isConnected());
    });
    return connection;
}

QWidget* RobotPanel::buildCommands() {
    commands_ = new QGroupBox(tr("Robot"), this);
    auto* grid = new QGridLayout(commands_);
    // Two columns of buttons: the panel fits a dock beside the value table.
    auto button = [this, grid](const QString& text, int row, int col, auto slot) {
        auto* b = new QPushButton(text, commands_);
        grid->addWidget(b, row, col);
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
    button(tr("Save to EEPROM"), 4, 0, [this] { monitor_.saveToEeprom(); });
    // A parameter in [0, 1] and its Set button on one row; typed as in the setup panel ("0,5", "1e-3").
    auto parameter = [this, grid, &button](const QString& name, double value, int row, auto set) {
        auto* box = new DecimalSpinBox(commands_);
        box->setRange(0, 1);
        box->setDecimals(3);
        box->setSingleStep(0.05);
        box->setValue(value);
        auto* pair = new QHBoxLayout;
        pair->addWidget(new QLabel(name, commands_));
        pair->addWidget(box, 1);
        grid->addLayout(pair, row, 0);
        button(tr("Set %1").arg(name), row, 1, [this, box, set] { (monitor_.*set)(box->value()); });
        return box;
    };
    gamma_ = parameter(tr("γ"), 0.9, 5, &robot::RobotMonitor::setGamma);
    epsilon_ = parameter(tr("ε"), 0.1, 6, &robot::RobotMonitor::setEpsilon);
    alpha_ = parameter(tr("α"), 0.5, 7, &robot::RobotMonitor::setAlpha);
    alpha_->setToolTip(tr("The learning rate of the robot's Q-learning"));
    algorithm_ = new QComboBox(commands_);
    algorithm_->addItem(tr("Value iteration"), static_cast<int>(proto::Algorithm::ValueIteration));
    algorithm_->addItem(tr("Q-learning"), static_cast<int>(proto::Algorithm::QLearning));
    algorithm_->setToolTip(tr("The algorithm the robot learns with on board"));
    grid->addWidget(algorithm_, 8, 0);
    button(tr("Set algorithm"), 8, 1,
           [this] { monitor_.setAlgorithm(static_cast<proto::Algorithm>(algorithm_->currentData().toInt())); });
    exploration_ = new QComboBox(commands_);
    exploration_->addItem(tr("Counter rule"), static_cast<int>(proto::Exploration::Counter));
    exploration_->addItem(tr("ε-greedy"), static_cast<int>(proto::Exploration::EpsilonGreedy));
    exploration_->setToolTip(
        tr("Counter rule: tries the moves it knows least, with a bonus in units of the "
           "rewards seen so far (the default after a reset); ε-greedy: the paper's rule"));
    grid->addWidget(exploration_, 9, 0);
    button(tr("Set exploration"), 9, 1, [this] { setExplorationOnRobot(); });
    seed_ = new QSpinBox(commands_);
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setValue(1);
    seed_->setToolTip(tr("The seed of the robot's exploration: different seeds give different runs"));
    auto* seedPair = new QHBoxLayout;
    seedPair->addWidget(new QLabel(tr("Seed"), commands_));
    seedPair->addWidget(seed_, 1);
    grid->addLayout(seedPair, 10, 0);
    button(tr("Set seed"), 10, 1, [this] { monitor_.setSeed(static_cast<uint32_t>(seed_->value())); });
    telemetry_ = new QCheckBox(tr("Telemetry: every step"), commands_);
    telemetry_->setToolTip(tr("The robot reports each step: the chart of c and the shown R follow it live"));
    telemetry_->setChecked(true);
    grid->addWidget(telemetry_, 11, 0, 1, 2);
    autoDownload_ = new QCheckBox(tr("Download R and V every refresh"), commands_);
    autoDownload_->setToolTip(tr("Keeps the value table on the robot's current V and R"));
    grid->addWidget(autoDownload_, 12, 0, 1, 2);
    return commands_;
}

void RobotPanel::setRefreshInterval(int ms) {
    if (ms <= 0) {
        refreshTimer_.stop();
        return;
    }
    refreshTimer_.start(ms);
}

QString RobotPanel::statusLine() const {
    if (!remotePort_.isEmpty() && !monitor_.isConnected()) return tr("in remote mode: %1").arg(remotePort_);
    if (!monitor_.isConnected() && !wantedPort_.isEmpty())
        return tr("not connected: trying %1 every 2 s (Disconnect stops)").arg(wantedPort_);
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
        .arg(QLocale().toString(s.bytesPerSecond(), 'f', 0));
}

void RobotPanel::connectToPort() {
    const QString port = port_->currentText().trimmed();
    if (port.isEmpty()) {
        message_->setText(tr("Choose a port or type a path"));
        return;
    }
    wantedPort_ = port;
    wantedBaud_ = baud_->currentData().toInt();
    // A Connect clicked again is told again.
    lastFailure_.clear();
    rememberPort(port);
    chart_->clear();
    clock_.restart();
    message_->setText(tr("Connecting to %1…").arg(port));
    monitor_.connectTo(wantedPort_, wantedBaud_);
    // Disconnect also stops the attempts at a port that does not answer (yet).
    updateConnection(monitor_.isConnected());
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
    if (virtualRobot_->isRunning()) {
        virtualRobot_->stop();
        message_->setText(tr("The virtual robot was stopped"));
    }
    updateConnection(monitor_.isConnected());
}

void RobotPanel::startVirtualRobot() {
    if (monitor_.isConnected() || !wantedPort_.isEmpty()) disconnectFromPort();
    QString error;
    const auto speed = static_cast<VirtualRobot::Speed>(speed_->currentData().toInt());
    if (!virtualRobot_->start(surface_->currentData().toString(), speed, &error)) {
        message_->setText(tr("Virtual robot: %1").arg(error));
        emit message(message_->text());
        return;
    }
    virtualSurface_ = surface_->currentText();
    message_->setText(tr("Starting the virtual robot on %1…").arg(virtualSurface_));
    updateConnection(false);
}

QString RobotPanel::currentPort() const {
    if (!wantedPort_.isEmpty()) return wantedPort_;
    return virtualRobot_->port();
}

QString RobotPanel::firmwareVersion() const {
    if (!monitor_.isConnected()) return {};
    return QStringLiteral("%1.%2").arg(monitor_.info().firmwareMajor).arg(monitor_.info().firmwareMinor);
}

void RobotPanel::setTypedPorts(const QStringList& ports) {
    typedPorts_ = ports;
    for (const QString& port : ports)
        if (port_->findText(port) < 0) port_->addItem(port);
}

void RobotPanel::rememberPort(const QString& port) {
    // A path typed once (a pseudo-terminal, /dev/rfcomm0) is offered again; a virtual robot's folder is not.
    if (!virtualRobot_->port().isEmpty() && port == virtualRobot_->port()) return;
    if (port_->findText(port) < 0) port_->addItem(port);
    if (typedPorts_.value(0) == port) return;
    typedPorts_.removeAll(port);
    typedPorts_.prepend(port);
    while (typedPorts_.size() > 8) typedPorts_.removeLast();
    emit typedPortsChanged(typedPorts_);
}

QString RobotPanel::handOver(int timeoutMs) {
    const QString port = currentPort();
    if (port.isEmpty()) return {};
    wantedPort_.clear();
    if (monitor_.isConnected() || monitor_.pending() > 0) {
        monitor_.disconnectFrom();
        QEventLoop wait;
        QTimer poll;
        poll.setInterval(10);
        QElapsedTimer clock;
        clock.start();
        connect(&poll, &QTimer::timeout, &wait, [&] {
            if ((!monitor_.isConnected() && monitor_.pending() == 0) || clock.elapsed() > timeoutMs) wait.quit();
        });
        poll.start();
        wait.exec();
    }
    stopShowingTables();
    remotePort_ = port;
    message_->setText(tr("%1 is in remote mode: the host's algorithm drives the robot").arg(port));
    updateConnection(monitor_.isConnected());
    return port;
}

void RobotPanel::takeBack(const QString& port) {
    if (port == remotePort_) remotePort_.clear();
    updateConnection(monitor_.isConnected());
    if (port.isEmpty() || monitor_.isConnected() || !wantedPort_.isEmpty()) return;
    port_->setCurrentText(port);
    connectToPort();
    message_->setText(tr("Remote mode has ended: connecting to %1 again").arg(port));
}

void RobotPanel::stopShowingTables() {
    if (!showingTables_) return;
    showingTables_ = false;
    hasRobotTables_ = false;
    tableSource_.clear();
    if (valueTable_) valueTable_->setSourceBanner(QString());
    emit showingRobotTablesChanged(false);
}

void RobotPanel::downloadTables() {
    monitor_.downloadTables();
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
    // In remote mode the run drives the robot: a Disconnect here would end the virtual robot under the run, a
    // Connect would find the port locked by it. Both wait, and say why, until another Kind gives the robot back.
    const bool remote = !remotePort_.isEmpty();
    const QString inRemoteMode =
        remote ? tr("Remote mode drives the robot at %1: choose another Kind in the setup panel to give it back "
                    "to this panel")
                     .arg(remotePort_)
               : QString();
    // While a port is tried again every 2 s, Connect is an attempt at once whose failure is told again.
    const bool trying = !connected && !wantedPort_.isEmpty();
    connect_->setEnabled(!connected && !remote);
    connect_->setToolTip(remote   ? inRemoteMode
                         : trying ? tr("Trying %1 every 2 s: Connect tries at once and says how it went, Disconnect "
                                       "stops trying")
                                        .arg(wantedPort_)
                                  : tr("Connects to the robot at the chosen port"));
    disconnect_->setEnabled(!remote && (connected || !wantedPort_.isEmpty() || virtualRobot_->isRunning()));
    disconnect_->setToolTip(remote ? inRemoteMode
                                   : tr("Closes the link to the robot; a virtual robot started here is stopped"));
    const bool canStart = !remote && !virtualRobot_->isRunning() && !VirtualRobot::executable().isEmpty();
    // The button greyed under the keyboard focus would hand it to the next widget down the panel, and the dock's
    // scroll area would follow it there, half hiding the connection's line: the focus goes to Disconnect instead.
    if (!canStart && startVirtual_->hasFocus() && disconnect_->isEnabled()) disconnect_->setFocus();
    startVirtual_->setEnabled(canStart);
    if (VirtualRobot::executable().isEmpty())
        startVirtual_->setToolTip(tr("crawlerlab-vcrawler is not found next to this program"));
    commands_->setEnabled(connected);
    if (!connected) status_->clear();
    // The servos stay shown (greyed with the panel's other robot commands) while a lost lab robot is reconnected.
    // The monitor's refresh after the Hello reads them.
    if (connected) {
        // "connected: firmware 1.0, 5x5" in full sight, wherever the dock's scroll area was.
        for (QWidget* up = parentWidget(); up; up = up->parentWidget())
            if (auto* scroll = qobject_cast<QScrollArea*>(up)) {
                scroll->ensureWidgetVisible(connection_, 0, 40);
                break;
            }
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
    // Numbers as the boxes above show them (German "0,900", "12.914").
    const QLocale locale;
    status_->setText(tr("%1, %2, %9; γ %3, ε %4, α %5; steps %6, state %7; counter c = %8")
                         .arg((s.mode & proto::ModeWalking) ? tr("walking") : tr("standing"), algorithm)
                         .arg(locale.toString(s.gamma / 32768.0, 'f', 3))
                         .arg(locale.toString(s.epsilon / 32768.0, 'f', 3))
                         .arg(locale.toString(s.alpha / 32768.0, 'f', 3))
                         .arg(locale.toString(static_cast<qlonglong>(s.steps)))
                         .arg(s.state)
                         .arg(locale.toString(static_cast<qlonglong>(monitor_.counter())))
                         .arg(exploration));
}

void RobotPanel::updateStatistics() {
    statistics_->setText(statisticsText());
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot panel for monitor mode: the robot learns on board, the panel
// connects to it over its radio (a serial port or a pseudo-terminal), sends
// every command of the protocol, shows the link statistics, refreshes status
// and counter every two seconds, and shows the downloaded V and R in the value
// table with the greedy policy from R + γV on the robot's grid. With telemetry
// on, every step the robot takes moves the chart of c and writes the reward it
// measured into the shown R; with auto-download, V and R follow periodically.
// On the lab robot (a servo bus in its Hello) the refresh also reads its
// servos, and a fault it reports shows at once.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <functional>

#include "robotlink/robot_monitor.h"
#include "sdk/world.h"

class QCheckBox;
class QComboBox;
class QSpinBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace crawlerlab::gui {

class CounterChart;
class ServoView;
class ValueTableView;
class VirtualRobot;

class RobotPanel : public QWidget {
    Q_OBJECT

public:
    explicit RobotPanel(QWidget* parent = nullptr);

    /** Where downloaded tables are shown. */
    void setValueTable(ValueTableView* view) { valueTable_ = view; }
    /** The world whose rewards Upload R sends (when its grid is the robot's); null: none. */
    void setWorldSource(std::function<const World*()> source) { worldSource_ = std::move(source); }
    /** The values Upload V sends (one per state of the robot's grid); empty: none. */
    void setValueSource(std::function<std::vector<double>()> source) { valueSource_ = std::move(source); }

    robot::RobotMonitor& monitor() { return monitor_; }
    QComboBox* portBox() const { return port_; }
    VirtualRobot* virtualRobot() const { return virtualRobot_; }
    QPushButton* virtualRobotButton() const { return startVirtual_; }
    /** The port connected to, or being reconnected to, or the virtual robot's; empty when none. */
    QString currentPort() const;
    /** "0.3" of a connected robot's Hello; empty when none is connected. */
    QString firmwareVersion() const;
    /** Paths typed into the port box (newest first), kept by the window between starts. */
    QStringList typedPorts() const { return typedPorts_; }
    void setTypedPorts(const QStringList& ports);
    /**
     * Lets go of the port for remote mode, where the host's agent drives the robot itself: disconnects the
     * monitor (leaving the virtual robot running) and waits up to `timeoutMs` for the port to close. Returns
     * the port, empty when there was none.
     */
    QString handOver(int timeoutMs = 5000);
    /**
     * Remote mode has ended and let go of `port`: the panel connects to it again (and keeps trying, as for a
     * lost link), so the robot is monitored as before remote mode took it.
     */
    void takeBack(const QString& port);
    /** The port remote mode drives (between handOver() and takeBack()); empty when not in remote mode. */
    QString remotePort() const { return remotePort_; }
    /** The value table shows the robot's downloaded tables (until the run's next frame takes it back). */
    bool showsRobotTables() const { return showingTables_; }
    /** Whence and when the shown robot tables came ("the robot's R and V from PORT (firmware 1.0), ..."). */
    QString tableSource() const { return tableSource_; }
    /** The value table goes back to the run's tables (the window calls it when the user asks). */
    void stopShowingTables();
    /** "connected: firmware 1.0, 5x5" (", lab robot" for the lab robot), "in remote mode: PORT" or "disconnected". */
    QString statusLine() const;
    QString statisticsText() const;
    /** The world built from the downloaded R (blocked edges), on which the value table draws the robot's V. */
    const World& robotWorld() const { return robotWorld_; }
    /** The robot's V as shown in the value table (the last download); empty before the first. */
    const std::vector<double>& robotValues() const { return robotValues_; }
    /** The refresh period; 0 stops it. */
    void setRefreshInterval(int ms);
    QCheckBox* telemetryBox() const { return telemetry_; }
    /** The exploration rule to set: data 0 epsilon-greedy, 1 the counter rule (protocol::Exploration). */
    QComboBox* explorationBox() const { return exploration_; }
    /** Sets the rule chosen in explorationBox() on the robot (its Set button). */
    void setExplorationOnRobot();
    QCheckBox* autoDownloadBox() const { return autoDownload_; }
    CounterChart* counterChart() const { return chart_; }
    /** The lab robot's servos; hidden unless the robot has a servo bus. */
    ServoView* servoView() const { return servos_; }
    /** Telemetry frames received since the panel was made. */
    long long telemetrySteps() const { return telemetrySteps_; }

public slots:
    void connectToPort();
    /** Disconnects; a virtual robot the panel started is stopped too. */
    void disconnectFromPort();
    /** Starts the virtual crawler on the chosen surface and speed, then connects to it. */
    void startVirtualRobot();
    void downloadTables();
    void uploadRewards();
    void uploadValues();

signals:
    /** A message for the window's status bar. */
    void message(const QString& text);
    /** A new path was typed into the port box and connected to. */
    void typedPortsChanged(const QStringList& ports);
    /** The value table shows the robot's tables (true, at every download) or the run's again (false). */
    void showingRobotTablesChanged(bool showing);

private:
    void updateConnection(bool connected);
    void updateStatus();
    void updateStatistics();
    void showTables();
    /** The value table: the robot's V, the shown R, the robot at `state`, after `steps`. */
    void paintRobotTables(int state, long long steps);
    void onTick();
    void onTelemetry(const std::vector<robot::proto::StepReport>& steps);
    void addCounterPoint(int counter);
    QWidget* buildConnection();
    QWidget* buildCommands();
    void rememberPort(const QString& port);
    void onServoFault();

    robot::RobotMonitor monitor_;
    QTimer refreshTimer_;
    QTimer telemetryTimer_;  ///< drains the telemetry frames a few times a second
    QElapsedTimer clock_;    ///< the chart's time axis
    ValueTableView* valueTable_ = nullptr;
    std::function<const World*()> worldSource_;
    std::function<std::vector<double>()> valueSource_;
    World robotWorld_;
    VirtualRobot* virtualRobot_ = nullptr;
    QComboBox* port_ = nullptr;
    QComboBox* surface_ = nullptr;
    QString virtualSurface_;  ///< the surface the running virtual robot was started on, as the panel named it
    QComboBox* speed_ = nullptr;
    QPushButton* startVirtual_ = nullptr;
    QStringList typedPorts_;
    bool showingTables_ = false;
    QString tableSource_;
    QComboBox* baud_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QLabel* connection_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* statistics_ = nullptr;
    QLabel* message_ = nullptr;
    QDoubleSpinBox* gamma_ = nullptr;
    QDoubleSpinBox* epsilon_ = nullptr;
    QDoubleSpinBox* alpha_ = nullptr;
    QComboBox* algorithm_ = nullptr;
    QComboBox* exploration_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QWidget* commands_ = nullptr;
    QCheckBox* telemetry_ = nullptr;
    QCheckBox* autoDownload_ = nullptr;
    CounterChart* chart_ = nullptr;
    ServoView* servos_ = nullptr;
    long long telemetrySteps_ = 0;
    uint64_t telemetryLostSeen_ = 0;
    bool hasRobotTables_ = false;  ///< robotWorld_ holds a download that telemetry may update
    std::vector<double> robotValues_;
    QString wantedPort_;   ///< reconnected to while the link is lost
    QString virtualPort_;  ///< the terminal of the virtual robot started here (gone when it ends)
    QString remotePort_;   ///< the port remote mode drives: the panel's link buttons leave it alone
    QString lastFailure_;  ///< the failure the window was last told of, not repeated while retrying
    int wantedBaud_ = 19200;
};

}  // namespace crawlerlab::gui

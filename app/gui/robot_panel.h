// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot panel for monitor mode: the robot learns on board, the panel
// connects to it over its radio (a serial port or a pseudo-terminal), sends
// every command of the protocol, shows the link statistics, refreshes status
// and counter every two seconds, and shows the downloaded V and R in the value
// table with the greedy policy from R + γV on the robot's grid.
#include <QTimer>
#include <QWidget>
#include <functional>

#include "app/gui/robot_monitor.h"
#include "sdk/world.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace crawlerlab::gui {

class ValueTableView;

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

    RobotMonitor& monitor() { return monitor_; }
    QComboBox* portBox() const { return port_; }
    /** "connected: firmware 1.0, 5x5" or "disconnected". */
    QString statusLine() const;
    QString statisticsText() const;
    /** The world built from the downloaded R (blocked edges), on which the value table draws the robot's V. */
    const World& robotWorld() const { return robotWorld_; }
    /** The refresh period; 0 stops it. */
    void setRefreshInterval(int ms);

public slots:
    void connectToPort();
    void disconnectFromPort();
    void downloadTables();
    void uploadRewards();
    void uploadValues();

signals:
    /** A message for the window's status bar. */
    void message(const QString& text);

private:
    void updateConnection(bool connected);
    void updateStatus();
    void updateStatistics();
    void showTables();

    RobotMonitor monitor_;
    QTimer refreshTimer_;
    ValueTableView* valueTable_ = nullptr;
    std::function<const World*()> worldSource_;
    std::function<std::vector<double>()> valueSource_;
    World robotWorld_;
    QComboBox* port_ = nullptr;
    QComboBox* baud_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QLabel* connection_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* statistics_ = nullptr;
    QLabel* message_ = nullptr;
    QDoubleSpinBox* gamma_ = nullptr;
    QDoubleSpinBox* epsilon_ = nullptr;
    QComboBox* algorithm_ = nullptr;
    QWidget* commands_ = nullptr;
    QString wantedPort_;  ///< reconnected to while the link is lost
    int wantedBaud_ = 19200;
};

}  // namespace crawlerlab::gui

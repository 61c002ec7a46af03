// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Monitor mode end to end: the robot panel connects to crawlerlab-vcrawler on
// a pseudo-terminal, the virtual robot learns on board (--autostart, full
// speed) while the panel downloads its V and R into the value table and reads
// the growing counter; telemetry moves the chart of c and the shown R; a robot
// killed in the middle of a download comes back without a restart. The lab
// robot's twin (--robot lab) shows its servos, and a stall under a heavy load.
// CRAWLERLAB_ROBOT_SCREENSHOT=PATH also saves the panel (after the telemetry test).
#include "app/gui/robot/robot_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <set>

#include "app/gui/robot/counter_chart.h"
#include "app/gui/robot/servo_view.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/main_window.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {
namespace {

class RobotPanelTest : public GuiTest {
protected:
    void SetUp() override {
        GuiTest::SetUp();
        port = dir.filePath(QStringLiteral("crawler0"));
        crawler.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    }
    /** The virtual crawler walking and learning from the start, at full speed or in real time (19200 baud). */
    void startCrawler(bool realTime = false, const QStringList& extra = {}) {
        QStringList args = QStringList{QStringLiteral("--pty"), port, QStringLiteral("--autostart")} + extra;
        if (!realTime) args << QStringLiteral("--speed") << QStringLiteral("max");
        crawler.start(QStringLiteral(CRAWLERLAB_VCRAWLER), args);
        ASSERT_TRUE(processUntil([this] { return QFileInfo::exists(port); }, 20000));
    }
    /** The panel in its dock, connected to the virtual crawler, nothing queued. */
    RobotPanel* connectPanel() {
        window->runCommands()->pause();
        settle();
        RobotPanel* panel = window->robotPanel();
        window->robotLinkDock()->show();
        window->robotLinkDock()->raise();
        panel->portBox()->setEditText(port);
        panel->connectToPort();
        EXPECT_TRUE(processUntil([&] { return panel->monitor().isConnected(); }, 20000));
        EXPECT_TRUE(processUntil([&] { return panel->monitor().pending() == 0; }, 20000));
        return panel;
    }
    void TearDown() override {
        GuiTest::TearDown();
        if (crawler.state() == QProcess::NotRunning) return;
        crawler.kill();
        crawler.waitForFinished(10000);
    }
    QTemporaryDir dir;
    QString port;
    QProcess crawler;
};

TEST_F(RobotPanelTest, TheRobotLearnsOnBoardWhileTheGuiMonitors) {
    startCrawler();
    window->runCommands()->pause();
    settle();
    RobotPanel* panel = window->robotPanel();
    ASSERT_TRUE(panel);
    window->robotLinkDock()->show();
    window->robotLinkDock()->raise();
    robot::RobotMonitor& monitor = panel->monitor();
    EXPECT_EQ(panel->statusLine(), QStringLiteral("disconnected"));

    panel->portBox()->setEditText(port);
    panel->connectToPort();
    ASSERT_TRUE(processUntil([&] { return monitor.isConnected(); }, 20000));
    EXPECT_TRUE(panel->statusLine().startsWith(QStringLiteral("connected: firmware ")))
        << panel->statusLine().toStdString();
    EXPECT_TRUE(panel->statusLine().endsWith(QStringLiteral(", 5x5")));
    EXPECT_FALSE(panel->servoView()->isVisibleTo(panel)) << "the prototype's hobby servos report nothing";

    // The counter grows between two reads: the robot walks and learns on board.
    ASSERT_TRUE(processUntil([&] { return monitor.pending() == 0 && monitor.counterReads() > 0; }, 20000));
    const long long reads = monitor.counterReads();
    const int32_t first = monitor.counter();
    processFor(1500);
    monitor.readCounter();
    ASSERT_TRUE(processUntil([&] { return monitor.counterReads() > reads && monitor.pending() == 0; }, 20000));
    EXPECT_GT(monitor.counter(), first);
    ASSERT_TRUE(monitor.hasStatus());
    EXPECT_TRUE(monitor.status().mode & robot::proto::ModeWalking);

    // The robot's exploration: the counter rule after a reset, epsilon-greedy when chosen in the panel.
    EXPECT_TRUE(monitor.status().mode & robot::proto::ModeCounterExploration);
    panel->explorationBox()->setCurrentIndex(panel->explorationBox()->findData(0));
    panel->setExplorationOnRobot();
    ASSERT_TRUE(processUntil(
        [&] { return monitor.pending() == 0 && !(monitor.status().mode & robot::proto::ModeCounterExploration); },
        20000));

    // Download V and R: the value table shows the robot's values on its 5x5 grid with the greedy cycle.
    const QImage before = window->valueTable()->grab().toImage();
    bool downloaded = false;
    std::vector<core::Value> shownAtDownload;  // telemetry goes on changing the shown R afterwards
    QObject::connect(&monitor, &robot::RobotMonitor::tablesDownloaded, [&] {
        downloaded = true;
        shownAtDownload = panel->robotWorld().rewards;
    });
    panel->downloadTables();
    ASSERT_TRUE(processUntil([&] { return downloaded; }, 30000));
    ASSERT_EQ(monitor.values().size(), 25u);
    ASSERT_EQ(monitor.rewards().size(), 100u);
    bool nonZeroV = false, nonZeroR = false;
    for (double v : monitor.values()) nonZeroV |= v != 0;
    for (int16_t r : monitor.rewards()) nonZeroR |= r != 0;
    EXPECT_TRUE(nonZeroV);
    EXPECT_TRUE(nonZeroR);
    EXPECT_EQ(panel->robotWorld().rows, 5);
    ASSERT_EQ(shownAtDownload.size(), monitor.rewards().size());
    for (size_t i = 0; i < monitor.rewards().size(); ++i) EXPECT_EQ(shownAtDownload[i], monitor.rewards()[i]);
    QApplication::processEvents();
    EXPECT_NE(window->valueTable()->grab().toImage(), before);
    EXPECT_TRUE(window->valueTable()->caption().contains(QStringLiteral("Policy cycle")) ||
                window->valueTable()->caption().contains(QStringLiteral("cycle")))
        << window->valueTable()->caption().toStdString();
    const robot::LinkStats& stats = monitor.stats();
    EXPECT_GT(stats.framesGood, 4u);
    EXPECT_TRUE(panel->statisticsText().contains(QStringLiteral("frames good")));

    // Killing the virtual crawler leaves the panel running and saying it is not connected (and tries again).
    crawler.kill();
    crawler.waitForFinished(10000);
    monitor.readCounter();
    ASSERT_TRUE(processUntil([&] { return !monitor.isConnected(); }, 30000));
    EXPECT_TRUE(panel->statusLine().startsWith(QStringLiteral("not connected: trying ")))
        << panel->statusLine().toStdString();
}

TEST_F(RobotPanelTest, TelemetryMovesTheCounterChartAndTheShownRewards) {
    // In real time, as on the robot's radio: at full speed the virtual crawler outruns the port between polls
    // and the pseudo-terminal drops frames (the panel then downloads again; telemetryLost counts them).
    startCrawler(/*realTime=*/true);
    RobotPanel* panel = connectPanel();
    robot::RobotMonitor& monitor = panel->monitor();
    ASSERT_TRUE(panel->telemetryBox()->isChecked()) << "telemetry is on by default";
    std::vector<robot::proto::StepReport> received;
    QObject::connect(&monitor, &robot::RobotMonitor::telemetryReceived,
                     [&](const std::vector<robot::proto::StepReport>& steps) {
                         received.insert(received.end(), steps.begin(), steps.end());
                     });
    // The panel may have polled telemetry while it connected, before `received` listened: count from here.
    const long long stepsBefore = panel->telemetrySteps();

    // A gap means frames were lost on the way; what failed meanwhile (a command given up as lost) says where.
    QStringList failures;
    QObject::connect(&monitor, &robot::RobotMonitor::commandFailed, [&](const QString& text) { failures << text; });

    // The robot reports every step: the chart follows c, one point per step.
    ASSERT_TRUE(processUntil([&] { return received.size() >= 30; }, 20000));
    EXPECT_GE(panel->counterChart()->pointCount(), 30);
    EXPECT_EQ(panel->telemetrySteps() - stepsBefore, static_cast<long long>(received.size()));
    for (size_t i = 1; i < received.size(); ++i)
        EXPECT_EQ(received[i].step, received[i - 1].step + 1)
            << "frame " << i << "; retried " << monitor.stats().framesRetried
            << "; failed: " << failures.join(QStringLiteral(" | ")).toStdString();
    ASSERT_TRUE(processUntil(
        [&] { return monitor.hasStatus() && (monitor.status().mode & robot::proto::ModeTelemetry); }, 20000));

    // After a download, telemetry writes each measured reward into the shown R, as Algorithm 1 does on board.
    // From a cleared R (stopped, so no step is under way), a second download after some walking must find
    // exactly the table the panel kept up to date.
    auto waitIdle = [&] { return processUntil([&] { return monitor.pending() == 0; }, 20000); };
    // The move under way when walking stops still ends, is learned from and reported. Waiting a fixed time for
    // its frame loses under load; settled is when the robot's own step count, read twice a while apart, stays
    // the same and the last frame received is that step's.
    auto telemetrySettled = [&] {
        long long previous = -1;
        for (int reads = 0; reads < 40; ++reads) {
            long long robotSteps = -1;
            const QMetaObject::Connection c = QObject::connect(&monitor, &robot::RobotMonitor::statusUpdated,
                                                               [&] { robotSteps = monitor.status().steps; });
            monitor.refresh();
            const bool read = processUntil([&] { return robotSteps >= 0 && monitor.pending() == 0; }, 20000);
            QObject::disconnect(c);
            if (!read) return false;
            if (robotSteps == previous && !received.empty() && received.back().step + 1 == robotSteps) return true;
            previous = robotSteps;
            processFor(400);
        }
        return false;
    };
    monitor.stopWalking();
    ASSERT_TRUE(waitIdle());
    ASSERT_TRUE(telemetrySettled());
    monitor.resetLearning();
    bool downloaded = false;
    QObject::connect(&monitor, &robot::RobotMonitor::tablesDownloaded, [&] { downloaded = true; });
    panel->downloadTables();
    ASSERT_TRUE(processUntil([&] { return downloaded; }, 30000));
    // A robot with the exploration rules (the 5x5 image) keeps a running mean of the counts in R and starts
    // untried pairs at its optimism: telemetry cannot patch that table, and the panel does not try.
    const bool runningMean = (monitor.info().capabilities & robot::proto::CapExploration) != 0;
    const std::vector<int16_t> cleared = monitor.rewards();
    const std::set<int16_t> clearedValues(cleared.begin(), cleared.end());
    if (runningMean)
        EXPECT_LE(clearedValues.size(), 2u) << "R after a reset: 0 for blocked moves, one optimism for the others";
    else
        for (int16_t r : cleared) ASSERT_EQ(r, 0) << "Reset learning clears R";
    monitor.startWalking();
    const size_t before = received.size();
    ASSERT_TRUE(processUntil([&] { return received.size() >= before + 40; }, 20000));
    monitor.stopWalking();
    ASSERT_TRUE(processUntil(
        [&] {
            return monitor.pending() == 0 && monitor.hasStatus() &&
                   !(monitor.status().mode & robot::proto::ModeWalking);
        },
        20000));
    ASSERT_TRUE(telemetrySettled());
    // The shown table's S stays on the robot's start cell (the middle of its grid) as the robot walks away.
    const int startCell = (monitor.info().rows / 2) * monitor.info().cols + monitor.info().cols / 2;
    EXPECT_EQ(panel->robotWorld().start, startCell) << "the S went with the robot to " << received.back().nextState;
    const std::vector<core::Value> shown = panel->robotWorld().rewards;
    int changed = 0;
    for (size_t i = 0; i < shown.size(); ++i) changed += shown[i] != cleared[i];
    if (runningMean)
        EXPECT_EQ(changed, 0) << "the shown R waits for the next download";
    else
        EXPECT_GT(changed, 0) << "telemetry wrote measured rewards into the shown R";
    EXPECT_EQ(monitor.stats().telemetryLost, 0u);
    downloaded = false;
    panel->downloadTables();
    ASSERT_TRUE(processUntil([&] { return downloaded; }, 30000));
    ASSERT_EQ(monitor.rewards().size(), shown.size());
    if (runningMean)
        EXPECT_NE(monitor.rewards(), cleared) << "the robot learned; the download shows it";
    else
        for (size_t i = 0; i < shown.size(); ++i) EXPECT_EQ(shown[i], monitor.rewards()[i]) << "R entry " << i;
    monitor.readCounter();
    ASSERT_TRUE(waitIdle());
    EXPECT_EQ(panel->counterChart()->lastCounter(), monitor.counter());

    const QByteArray shot = qgetenv("CRAWLERLAB_ROBOT_SCREENSHOT");
    if (!shot.isEmpty()) {
        monitor.startWalking();
        processFor(8000);  // the chart shows the walk, the pause, and learning from a cleared R
        EXPECT_TRUE(window->robotLinkDock()->grab().save(QString::fromLocal8Bit(shot), "PNG"));
        EXPECT_TRUE(window->grab().save(QString::fromLocal8Bit(shot) + QStringLiteral(".window.png"), "PNG"));
    }
}

TEST_F(RobotPanelTest, KillingTheRobotMidDownloadShowsDisconnectedAndItReconnectsWhenItComesBack) {
    startCrawler(/*realTime=*/true);  // a download takes about 190 ms at 19200 baud: long enough to cut
    RobotPanel* panel = connectPanel();
    robot::RobotMonitor& monitor = panel->monitor();
    QStringList failures;
    QObject::connect(&monitor, &robot::RobotMonitor::commandFailed, [&](const QString& text) { failures << text; });
    bool downloaded = false;
    QObject::connect(&monitor, &robot::RobotMonitor::tablesDownloaded, [&] { downloaded = true; });

    panel->downloadTables();
    processFor(60);
    ASSERT_GT(monitor.pending(), 0) << "the download is still under way";
    crawler.kill();
    crawler.waitForFinished(10000);
    ASSERT_TRUE(processUntil([&] { return !monitor.isConnected(); }, 30000));
    EXPECT_FALSE(downloaded);
    // Not connected, and tried again (a robot switched off comes back): the line says so; Connect is an attempt at
    // once, Disconnect stops trying.
    EXPECT_TRUE(panel->statusLine().startsWith(QStringLiteral("not connected: trying ")))
        << panel->statusLine().toStdString();
    const auto button = [&](const QString& text) {
        for (QPushButton* b : panel->findChildren<QPushButton*>())
            if (b->text() == text) return b;
        return static_cast<QPushButton*>(nullptr);
    };
    ASSERT_TRUE(button(QStringLiteral("Connect")) && button(QStringLiteral("Disconnect")));
    EXPECT_TRUE(button(QStringLiteral("Connect"))->isEnabled());
    EXPECT_TRUE(button(QStringLiteral("Disconnect"))->isEnabled());
    EXPECT_TRUE(failures.join('\n').contains(QStringLiteral("Download failed: disconnected")))
        << failures.join('\n').toStdString();

    // The window goes on working meanwhile: the simulation steps.
    const long long steps = runner().snapshot().steps;
    window->runControls()->nextAction()->trigger();
    settle();
    EXPECT_EQ(runner().snapshot().steps, steps + 1);

    // The robot comes back on the same port: the panel, retrying every two seconds, connects by itself.
    startCrawler(/*realTime=*/true);
    ASSERT_TRUE(processUntil([&] { return monitor.isConnected(); }, 30000));
    EXPECT_TRUE(panel->statusLine().startsWith(QStringLiteral("connected: firmware ")));
    ASSERT_TRUE(processUntil([&] { return monitor.pending() == 0; }, 20000));
    panel->downloadTables();
    ASSERT_TRUE(processUntil([&] { return downloaded; }, 30000));
    EXPECT_EQ(monitor.rewards().size(), 100u);
    EXPECT_EQ(monitor.values().size(), 25u);
}

TEST_F(RobotPanelTest, TheLabRobotsServosShowAndAStallUnderAHeavyLoadIsReported) {
    // 20 kg on the body: more than the AX-12s' holding torque lifts on some moves (firmware/sim/lab_crawler_load.h).
    startCrawler(/*realTime=*/true,
                 {QStringLiteral("--robot"), QStringLiteral("lab"), QStringLiteral("--payload"), QStringLiteral("20")});
    window->runCommands()->pause();
    settle();
    RobotPanel* panel = window->robotPanel();
    window->robotLinkDock()->show();
    window->robotLinkDock()->raise();
    robot::RobotMonitor& monitor = panel->monitor();
    QStringList messages;
    QObject::connect(panel, &RobotPanel::message, [&](const QString& text) { messages << text; });
    // As a user would: type the port, click Connect.
    QLineEdit* portEdit = panel->portBox()->lineEdit();
    portEdit->clear();
    QTest::keyClicks(portEdit, port);
    QPushButton* connect = nullptr;
    for (QPushButton* b : panel->findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Connect")) connect = b;
    ASSERT_TRUE(connect);
    QTest::mouseClick(connect, Qt::LeftButton);
    ASSERT_TRUE(processUntil([&] { return monitor.isConnected(); }, 20000));
    EXPECT_TRUE(panel->statusLine().endsWith(QStringLiteral(", 5x5, lab robot"))) << panel->statusLine().toStdString();

    // The refresh after the Hello reads both servos: their columns show the AX-12s' readings.
    ServoView* view = panel->servoView();
    EXPECT_TRUE(view->isVisibleTo(panel));
    QTableWidget* table = view->table();
    ASSERT_TRUE(processUntil([&] { return table->columnCount() == 2; }, 20000));
    EXPECT_EQ(table->horizontalHeaderItem(0)->text(), QStringLiteral("Arm (ID 1)"));
    EXPECT_EQ(table->horizontalHeaderItem(1)->text(), QStringLiteral("Hand (ID 2)"));
    const robot::ServoStatus& status = monitor.servoStatus();
    ASSERT_EQ(status.servos.size(), 2u);
    for (int servo = 0; servo < 2; ++servo) {
        const robot::proto::ServoReading& r = status.servos[static_cast<size_t>(servo)];
        // What the cells say is the reading, in the AX-12's units (0.1 V; 0..1023 over 0..300 degrees).
        EXPECT_EQ(table->item(ServoView::VoltageRow, servo)->text(), QString::number(r.voltage / 10.0, 'f', 1) + " V");
        EXPECT_EQ(table->item(ServoView::TemperatureRow, servo)->text(), QString::number(r.temperature) + " °C");
        EXPECT_GE(r.voltage, 90);  // the AX-12's supply range, 9 to 12 V
        EXPECT_LE(r.voltage, 120);
        EXPECT_GT(r.temperature, 0);
        EXPECT_TRUE(r.flags & robot::proto::ServoAnswering);
    }

    // Walking with the load, a move stalls: the robot reports it, the panel says so and shows the last fault.
    ASSERT_TRUE(processUntil([&] { return monitor.servoStatus().faults > 0; }, 30000));
    ASSERT_TRUE(processUntil([&] { return messages.join('\n').contains(QStringLiteral("Servo fault: ")); }, 5000))
        << messages.join('\n').toStdString();
    EXPECT_TRUE(messages.join('\n').contains(QStringLiteral("the move is not learned from")));
    EXPECT_TRUE(view->countersText().contains(QStringLiteral("last fault: "))) << view->countersText().toStdString();
    // The robot walks on (it recovers on its own): its step count still grows.
    ASSERT_TRUE(processUntil([&] { return monitor.pending() == 0 && monitor.hasStatus(); }, 20000));
    const uint32_t steps = monitor.status().steps;
    processFor(2500);
    EXPECT_GT(monitor.status().steps, steps);

    const QByteArray shot = qgetenv("CRAWLERLAB_ROBOT_SCREENSHOT");
    if (!shot.isEmpty()) {
        EXPECT_TRUE(window->robotLinkDock()->grab().save(QString::fromLocal8Bit(shot) + ".lab.png"));
    }
}

}  // namespace
}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Monitor mode end to end: the robot panel connects to crawlerlab-vcrawler on
// a pseudo-terminal, the virtual robot learns on board (--autostart, full
// speed) while the panel downloads its V and R into the value table and reads
// the growing counter. CRAWLERLAB_ROBOT_SCREENSHOT=PATH also saves the panel.
#include "app/gui/robot_panel.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include "app/gui/value_table_view.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {
namespace {

class RobotPanelTest : public GuiTest {
protected:
    void SetUp() override {
        GuiTest::SetUp();
        port = dir.filePath(QStringLiteral("crawler0"));
        crawler.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        crawler.start(QStringLiteral(CRAWLERLAB_VCRAWLER), {QStringLiteral("--pty"), port, QStringLiteral("--speed"),
                                                            QStringLiteral("max"), QStringLiteral("--autostart")});
        ASSERT_TRUE(processUntil([this] { return QFileInfo::exists(port); }, 20000));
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
    window->pause();
    settle();
    RobotPanel* panel = window->robotPanel();
    ASSERT_TRUE(panel);
    window->robotLinkDock()->show();
    window->robotLinkDock()->raise();
    RobotMonitor& monitor = panel->monitor();
    EXPECT_EQ(panel->statusLine(), QStringLiteral("disconnected"));

    panel->portBox()->setEditText(port);
    panel->connectToPort();
    ASSERT_TRUE(processUntil([&] { return monitor.isConnected(); }, 20000));
    EXPECT_TRUE(panel->statusLine().startsWith(QStringLiteral("connected: firmware ")))
        << panel->statusLine().toStdString();
    EXPECT_TRUE(panel->statusLine().endsWith(QStringLiteral(", 5x5")));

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

    // Download V and R: the value table shows the robot's values on its 5x5 grid with the greedy cycle.
    const QImage before = window->valueTable()->grab().toImage();
    bool downloaded = false;
    QObject::connect(&monitor, &RobotMonitor::tablesDownloaded, [&] { downloaded = true; });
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
    for (size_t i = 0; i < monitor.rewards().size(); ++i)
        EXPECT_EQ(panel->robotWorld().rewards[i], monitor.rewards()[i]);
    QApplication::processEvents();
    EXPECT_NE(window->valueTable()->grab().toImage(), before);
    EXPECT_TRUE(window->valueTable()->caption().contains(QStringLiteral("Policy cycle")) ||
                window->valueTable()->caption().contains(QStringLiteral("cycle")))
        << window->valueTable()->caption().toStdString();
    const robot::LinkStats& stats = monitor.stats();
    EXPECT_GT(stats.framesGood, 4u);
    EXPECT_TRUE(panel->statisticsText().contains(QStringLiteral("frames good")));

    const QByteArray shot = qgetenv("CRAWLERLAB_ROBOT_SCREENSHOT");
    if (!shot.isEmpty()) {
        processFor(300);
        EXPECT_TRUE(window->robotLinkDock()->grab().save(QString::fromLocal8Bit(shot), "PNG"));
        EXPECT_TRUE(window->grab().save(QString::fromLocal8Bit(shot) + QStringLiteral(".window.png"), "PNG"));
    }

    // Killing the virtual crawler leaves the panel running and showing "disconnected".
    crawler.kill();
    crawler.waitForFinished(10000);
    monitor.readCounter();
    ASSERT_TRUE(processUntil([&] { return !monitor.isConnected(); }, 30000));
    EXPECT_EQ(panel->statusLine(), QStringLiteral("disconnected"));
}

}  // namespace
}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The robot panel's virtual robot and what the views say about their source, with clicks as a person gives
// them: "Start virtual robot" starts crawlerlab-vcrawler with the panel's surface and speed and connects;
// Disconnect and closing the window end it (no process is left); downloaded tables carry their source in the
// table's banner and the setup panel's note until the run's tables are asked back; a typed port is offered
// again at the next start; an algorithm without Q has no Q view, and the legend follows the view.
#include "app/gui/robot/virtual_robot.h"

#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QScrollArea>
#include <QStatusBar>
#include <algorithm>
#include <csignal>
#include <set>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/table_source_note.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/window_settings.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {
namespace {

/** The process `pid` exists (a zombie counts as gone: it has ended). */
bool processAlive(qint64 pid) {
    QFile status(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!status.open(QIODevice::ReadOnly)) return false;
    // "pid (name) S ...": the state follows the name's closing parenthesis.
    const QByteArray line = status.readAll();
    const int close = line.lastIndexOf(')');
    return close > 0 && close + 2 < line.size() && line[close + 2] != 'Z';
}

class VirtualRobotTest : public GuiTest {
protected:
    void SetUp() override {
        qputenv("CRAWLERLAB_VCRAWLER", CRAWLERLAB_VCRAWLER);
        GuiTest::SetUp();
        window->robotLinkDock()->show();
        window->robotLinkDock()->raise();
        QApplication::processEvents();
    }
    RobotPanel& panel() { return *window->robotPanel(); }
    /** Chooses `surface` and `speed` in the panel and clicks Start virtual robot; waits for the connection. */
    void startFromPanel(const QString& surface, VirtualRobot::Speed speed) {
        choose(panel().findChild<QComboBox*>(QStringLiteral("virtualSurface")), surface);
        choose(panel().findChild<QComboBox*>(QStringLiteral("virtualSpeed")), int(speed));
        click(panel(), QStringLiteral("Start virtual robot"));
        ASSERT_TRUE(
            processUntil([&] { return panel().monitor().isConnected() && panel().monitor().pending() == 0; }, 30000))
            << "the virtual robot did not connect";
    }
};

TEST_F(VirtualRobotTest, StartsWithThePanelsChoicesAndLeavesNoProcessBehind) {
    startFromPanel(QStringLiteral("snow"), VirtualRobot::Speed::Fast);
    const qint64 first = panel().virtualRobot()->processId();
    ASSERT_GT(first, 0);
    const QStringList arguments = commandLineOf(first);
    EXPECT_EQ(arguments.value(arguments.indexOf("--surface") + 1), "snow") << arguments.join(' ').toStdString();
    EXPECT_EQ(arguments.value(arguments.indexOf("--speed") + 1), "max") << arguments.join(' ').toStdString();
    const QString port = panel().currentPort();
    EXPECT_TRUE(QFileInfo::exists(port));
    EXPECT_FALSE(panel().typedPorts().contains(port)) << "a virtual robot's private terminal is not remembered";

    // Disconnect stops it, and its terminal goes with it.
    click(panel(), QStringLiteral("Disconnect"));
    EXPECT_TRUE(processUntil([&] { return !processAlive(first); }, 10000)) << "the virtual robot still runs";
    EXPECT_FALSE(QFileInfo::exists(port));
    EXPECT_FALSE(panel().monitor().isConnected());

    // Started again, then the window closes (as the program quits): no virtual robot is left.
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::Fast);
    const qint64 second = panel().virtualRobot()->processId();
    ASSERT_TRUE(processAlive(second));
    window->close();
    window.reset();
    EXPECT_TRUE(processUntil([&] { return !processAlive(second); }, 10000)) << "an orphan virtual robot";
}

TEST_F(VirtualRobotTest, AVirtualRobotThatDiesIsSaidAndCanBeStartedAgain) {
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::Fast);
    const qint64 pid = panel().virtualRobot()->processId();
    ASSERT_EQ(::kill(static_cast<pid_t>(pid), SIGKILL), 0);
    ASSERT_TRUE(processUntil([&] { return !panel().virtualRobot()->isRunning(); }, 10000));
    // The status bar says it, rather than a panel that silently shows "disconnected".
    EXPECT_TRUE(processUntil([&] { return window->statusBar()->currentMessage().startsWith("Virtual robot: "); }, 5000))
        << window->statusBar()->currentMessage().toStdString();
    QAbstractButton* start = buttonNamed(panel(), QStringLiteral("Start virtual robot"));
    ASSERT_TRUE(start);
    EXPECT_TRUE(processUntil([&] { return start->isEnabled(); }, 5000)) << "Start virtual robot stays greyed";
    // Its terminal is gone with it: no attempts every 2 s under "disconnected" with both buttons enabled.
    EXPECT_TRUE(window->statusBar()->currentMessage().endsWith("its port is gone with it: start it again"))
        << window->statusBar()->currentMessage().toStdString();
    processFor(2500);  // one retry's time
    EXPECT_FALSE(panel().monitor().isConnected());
    EXPECT_FALSE(buttonNamed(panel(), QStringLiteral("Disconnect"))->isEnabled()) << "nothing to stop";
    EXPECT_TRUE(buttonNamed(panel(), QStringLiteral("Connect"))->isEnabled());
    EXPECT_EQ(panel().statusLine().toStdString(), "disconnected");
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::Fast);
    EXPECT_NE(panel().virtualRobot()->processId(), pid);
}

// Start virtual robot, clicked low in a short dock: the button greys as the robot starts, and the focus (and the
// dock's scroll area after it) went down the panel, half hiding "connected: firmware …". The line stays in sight.
TEST_F(VirtualRobotTest, StartingTheVirtualRobotKeepsTheConnectionLineInSight) {
    QScrollArea* scroll = nullptr;
    for (QWidget* up = panel().parentWidget(); up && !scroll; up = up->parentWidget())
        scroll = qobject_cast<QScrollArea*>(up);
    ASSERT_TRUE(scroll);
    scroll->setFixedHeight(240);  // the dock under the curves on a projector
    processFor(50);
    QAbstractButton* start = buttonNamed(panel(), QStringLiteral("Start virtual robot"));
    ASSERT_TRUE(start);
    scroll->ensureWidgetVisible(start);  // scrolled down to it, as the teacher did
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    start->setFocus(Qt::MouseFocusReason);  // where the click leaves the focus
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::Fast);
    processFor(100);
    QLabel* line = nullptr;
    for (QLabel* label : panel().findChildren<QLabel*>())
        if (label->text().startsWith(QLatin1String("connected: firmware"))) line = label;
    ASSERT_TRUE(line) << panel().statusLine().toStdString();
    const QRect inViewport(line->mapTo(scroll->viewport(), QPoint(0, 0)), line->size());
    EXPECT_TRUE(scroll->viewport()->rect().contains(inViewport))
        << "the line at y " << inViewport.y() << " to " << inViewport.bottom() << " of a viewport of "
        << scroll->viewport()->height();
}

TEST_F(VirtualRobotTest, DownloadedTablesNameTheirSourceUntilTheRunsTablesAreBack) {
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::Fast);
    TableSourceNote* note = window->setupPanel()->tableSourceNote();
    EXPECT_FALSE(note->isVisibleTo(window.get()));
    click(panel(), QStringLiteral("Download R and V"));
    ASSERT_TRUE(processUntil([&] { return panel().showsRobotTables(); }, 20000));
    const QString banner = window->valueTable()->sourceBanner();
    EXPECT_TRUE(banner.startsWith("R, V from the virtual robot on carpet")) << banner.toStdString();
    EXPECT_TRUE(banner.contains(" · firmware " + panel().firmwareVersion() + " · ")) << banner.toStdString();
    EXPECT_TRUE(note->isVisibleTo(window.get()));
    EXPECT_TRUE(note->text().contains("the virtual robot on carpet")) << note->text().toStdString();
    EXPECT_TRUE(note->text().contains("not the run set up below")) << note->text().toStdString();
    // The run's table is not drawn over the robot's while it runs.
    window->refreshNow();
    EXPECT_EQ(window->valueTable()->sourceBanner(), banner);

    // The note's button: the table is the run's again, the banner and the note go.
    QTest::mouseClick(note->backButton(), Qt::LeftButton);
    EXPECT_FALSE(panel().showsRobotTables());
    EXPECT_TRUE(window->valueTable()->sourceBanner().isEmpty());
    EXPECT_FALSE(note->isVisibleTo(window.get()));
    processFor(100);
    EXPECT_TRUE(window->valueTable()->hasTable());
}

TEST_F(VirtualRobotTest, TypedPortsAreOfferedAgainAtTheNextStart) {
    setRememberedPorts({});
    const QString typed = QStringLiteral("/tmp/crawlerlab-no-such-port-%1").arg(QCoreApplication::applicationPid());
    QComboBox* ports = panel().portBox();
    typeInto(ports->lineEdit(), typed);
    click(panel(), QStringLiteral("Connect"));
    EXPECT_EQ(panel().typedPorts().value(0), typed);
    click(panel(), QStringLiteral("Disconnect"));
    window.reset();
    window = std::make_unique<MainWindow>(*session);
    EXPECT_GE(window->robotPanel()->portBox()->findText(typed), 0) << "the typed path is not offered again";
    setRememberedPorts({});
}

TEST_F(VirtualRobotTest, AnAlgorithmWithoutQHasNoQViewAndTheLegendFollows) {
    SetupPanel& setup = *window->setupPanel();
    choose(setup.algorithmBox(), QStringLiteral("qlearning"));
    QTest::keyClick(window.get(), Qt::Key_Q);
    ASSERT_TRUE(window->valueTable()->showQ());
    EXPECT_TRUE(window->valueTable()->legend().startsWith("Q(s,a)")) << window->valueTable()->legend().toStdString();
    choose(setup.algorithmBox(), QStringLiteral("nnapprox"));
    ASSERT_EQ(session->choice().agentId, "nnapprox");
    settle();
    EXPECT_FALSE(window->valueTable()->showQ());
    EXPECT_TRUE(window->valueTable()->legend().startsWith("V(s)")) << window->valueTable()->legend().toStdString();
    QAction* showQ = nullptr;
    for (QAction* action : window->findChildren<QAction*>())
        if (action->shortcut() == QKeySequence(Qt::Key_Q)) showQ = action;
    ASSERT_TRUE(showQ);
    EXPECT_FALSE(showQ->isEnabled());
    EXPECT_FALSE(showQ->isChecked());
    QTest::keyClick(window.get(), Qt::Key_Q);
    EXPECT_FALSE(window->valueTable()->showQ()) << "Q for an algorithm that learns none";
}

// Remote mode on a robot that moves in real time: Full speed (F) keeps the window's step counter and table
// moving with the robot's steps, as Run does; leaving remote mode gives the robot back to the panel, which
// connects to it again, its commands usable.
TEST_F(VirtualRobotTest, RemoteModeAtFullSpeedShowsEveryMoveAndGivesTheRobotBackAfterwards) {
    startFromPanel(QStringLiteral("carpet"), VirtualRobot::Speed::RealTime);
    const QString port = panel().currentPort();
    SetupPanel& setup = *window->setupPanel();
    choose(setup.algorithmBox(), QStringLiteral("qlearning"));
    choose(setup.environmentBox(), QStringLiteral("serial-crawler"));
    ASSERT_EQ(session->choice().environmentId, "serial-crawler");
    ASSERT_FALSE(panel().monitor().isConnected()) << "remote mode has the port";
    // The title names what learns: the robot at its port, not an untitled world.
    EXPECT_EQ(window->windowTitle(), QStringLiteral("Crawler robot (serial link) at %1[*] — CrawlerLab").arg(port));
    // The panel's link buttons cannot pull the robot from under the run: both are greyed and say why, and a
    // click on them leaves the virtual robot running.
    for (const QString& name : {QStringLiteral("Connect"), QStringLiteral("Disconnect")}) {
        QAbstractButton* button = buttonNamed(panel(), name);
        ASSERT_TRUE(button) << name.toStdString();
        EXPECT_FALSE(button->isEnabled()) << name.toStdString() << " is usable in remote mode";
        EXPECT_TRUE(button->toolTip().contains("Remote mode drives the robot at " + port))
            << button->toolTip().toStdString();
        QTest::mouseClick(button, Qt::LeftButton);
    }
    EXPECT_TRUE(panel().virtualRobot()->isRunning()) << "a click in the panel ended the robot remote mode drives";
    EXPECT_EQ(panel().statusLine(), "in remote mode: " + port);

    QTest::keyClick(window.get(), Qt::Key_F);
    ASSERT_TRUE(runner().isRunning());
    const auto shownSteps = [&] {
        return window->runControls()->stepText().section(QLatin1Char(' '), 1, 1).remove(QLatin1Char(',')).toLongLong();
    };
    // The counter follows the robot's moves one by one (a move takes far longer than a frame), rather than in
    // jumps of the 64 steps a tabular run makes between two looks at the clock.
    const long long start = shownSteps();
    std::set<long long> seen;
    EXPECT_TRUE(processUntil(
        [&] {
            seen.insert(shownSteps());
            return shownSteps() >= start + 20;
        },
        60000))
        << "the window still shows " << window->runControls()->stepText().toStdString() << " at full speed";
    const auto between =
        std::count_if(seen.begin(), seen.end(), [&](long long n) { return n > start && n <= start + 20; });
    EXPECT_GE(between, 5) << "the window showed " << between << " counts on the way to " << start + 20;
    QTest::keyClick(window.get(), Qt::Key_P);
    ASSERT_TRUE(processUntil([&] { return !runner().isRunning(); }, 20000));

    choose(setup.environmentBox(), QStringLiteral("crawler-table"));
    ASSERT_EQ(session->choice().environmentId, "crawler-table");
    EXPECT_TRUE(
        processUntil([&] { return panel().monitor().isConnected() && panel().monitor().pending() == 0; }, 20000))
        << "the panel did not take the robot back: " << panel().statusLine().toStdString();
    EXPECT_EQ(panel().currentPort(), port);
    QAbstractButton* walk = buttonNamed(panel(), QStringLiteral("Start walking"));
    ASSERT_TRUE(walk);
    EXPECT_TRUE(walk->isEnabled()) << "the robot's commands stay greyed";
}

}  // namespace
}  // namespace crawlerlab::gui::testing

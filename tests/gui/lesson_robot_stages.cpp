// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "lesson_robot_stages.h"

#include <QDockWidget>
#include <QFile>
#include <QScrollArea>
#include <QTabBar>
#include <cmath>
#include <set>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/virtual_robot.h"
#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/table_source_note.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/session/learning_session.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/main_window.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

namespace {
const char* const kRun = "crawlerlab::gui::RunControls";
const char* const kPanel = "crawlerlab::gui::RobotPanel";
const char* const kWindow = "crawlerlab::gui::MainWindow";

/** As a person scrolls a dock until `widget` is in sight. */
void scrollTo(QWidget* widget) {
    for (QWidget* up = widget->parentWidget(); up; up = up->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(up)) area->ensureWidgetVisible(widget);
}

/** Clicks the tab reading `title` among the window's tabbed docks, when it is not the current one. */
void clickDockTab(QMainWindow& window, const QString& title) {
    for (QTabBar* tabs : window.findChildren<QTabBar*>()) {
        for (int i = 0; i < tabs->count(); ++i) {
            if (tabs->tabText(i) != title || tabs->currentIndex() == i) continue;
            QTest::mouseClick(tabs, Qt::LeftButton, {}, tabs->tabRect(i).center());
            return;
        }
    }
}

/** Scrolls to and clicks the robot panel's button reading `text`. */
void clickInPanel(RobotPanel& panel, const char* text) {
    QAbstractButton* button = buttonNamed(panel, shown(kPanel, text));
    ASSERT_TRUE(button) << text;
    scrollTo(button);
    click(panel, shown(kPanel, text));
}

long long steps(LearningSession& session) {
    return session.runner().snapshot().steps;
}
}  // namespace

void playRobotStages(MainWindow& window, LearningSession& session, const StageShooter& shoot) {
    RobotPanel& panel = *window.robotPanel();
    robot::RobotMonitor& monitor = panel.monitor();

    // View → Robot link: the panel, in the tab beside the robot view.
    if (!window.robotLinkDock()->isVisible()) chooseMenu(window, shown(kWindow, "&View"), shown(kWindow, "Robot link"));
    ASSERT_TRUE(waitFor([&] { return !window.robotLinkDock()->isHidden(); }, 10000));
    clickDockTab(window, shown(kWindow, "Robot link"));
    ASSERT_TRUE(waitFor([&] { return panel.isVisible(); }, 10000)) << "the robot link's tab is not in front";

    // Start virtual robot, on the carpet in real time as chosen in the panel: the panel connects to it.
    auto* surface = panel.findChild<QComboBox*>(QStringLiteral("virtualSurface"));
    auto* speed = panel.findChild<QComboBox*>(QStringLiteral("virtualSpeed"));
    ASSERT_TRUE(surface && speed);
    scrollTo(surface);
    choose(surface, QStringLiteral("carpet"));
    choose(speed, int(VirtualRobot::Speed::RealTime));
    clickInPanel(panel, "Start virtual robot");
    ASSERT_TRUE(waitFor([&] { return monitor.isConnected() && monitor.pending() == 0; }, 30000))
        << "the virtual robot did not connect";
    const QString port = panel.currentPort();
    ASSERT_FALSE(port.isEmpty());
    const QStringList arguments = commandLineOf(panel.virtualRobot()->processId());
    EXPECT_EQ(arguments.value(arguments.indexOf("--surface") + 1), "carpet") << arguments.join(' ').toStdString();
    EXPECT_EQ(arguments.value(arguments.indexOf("--speed") + 1), "realtime") << arguments.join(' ').toStdString();
    EXPECT_TRUE(panel.statusLine().startsWith(shown(kPanel, "connected: firmware %1.%2, %3x%4").section('%', 0, 0)))
        << panel.statusLine().toStdString();
    shoot(QStringLiteral("virtual-robot"), window.robotLinkDock());

    // Walk: the robot steps on board, each step reported (telemetry), the chart of c follows.
    const long long reported = panel.telemetrySteps();
    clickInPanel(panel, "Start walking");
    ASSERT_TRUE(waitFor([&] { return panel.telemetrySteps() >= reported + 5; }, 30000)) << "the robot did not walk";
    ASSERT_TRUE(monitor.hasStatus());

    // Download R and V: the table is the robot's, and both the banner and the setup panel say whence.
    clickInPanel(panel, "Download R and V");
    ASSERT_TRUE(waitFor([&] { return panel.showsRobotTables(); }, 20000)) << "no tables came";
    const QString firmware = panel.firmwareVersion();
    EXPECT_FALSE(firmware.isEmpty());
    const QString banner = window.valueTable()->sourceBanner();
    // Named as what it is: the virtual robot on its surface, not its private terminal's temporary path.
    const QString source = shown(kPanel, "the virtual robot on %1").arg(surface->currentText());
    EXPECT_TRUE(banner.contains(source) && banner.contains(firmware)) << banner.toStdString();
    TableSourceNote* note = window.setupPanel()->tableSourceNote();
    EXPECT_TRUE(note->isVisible());
    EXPECT_TRUE(note->text().contains(source)) << note->text().toStdString();
    EXPECT_EQ(panel.robotWorld().rows, monitor.info().rows);

    // The counter: c read from the robot, shown in the panel's status.
    const long long reads = monitor.counterReads();
    clickInPanel(panel, "Read counter");
    ASSERT_TRUE(waitFor([&] { return monitor.counterReads() > reads && monitor.pending() == 0; }, 20000));
    window.refreshNow();
    shoot(QStringLiteral("robot-tables"), nullptr);
    clickInPanel(panel, "Stop walking");
    ASSERT_TRUE(waitFor([&] { return monitor.pending() == 0; }, 20000));

    // Remote mode with Q-learning and its counter exploration rule: the host's algorithm drives the robot.
    SetupPanel& setup = *window.setupPanel();
    choose(setup.algorithmBox(), QStringLiteral("qlearning"));
    ASSERT_EQ(session.choice().agentId, "qlearning");
    EXPECT_FALSE(panel.showsRobotTables()) << "the run's tables come back with a new run";
    EXPECT_TRUE(window.valueTable()->sourceBanner().isEmpty());
    EXPECT_FALSE(note->isVisible());
    choose(qobject_cast<QComboBox*>(setup.agentEditor()->editorFor(QStringLiteral("exploration"))),
           QStringLiteral("counter"));
    ASSERT_EQ(session.choice().agentParameters.value("exploration").toString(), "counter");
    choose(setup.environmentBox(), QStringLiteral("serial-crawler"));
    ASSERT_EQ(session.choice().environmentId, "serial-crawler") << window.errorBanner()->message().toStdString();
    EXPECT_EQ(session.choice().environmentParameters.value("port").toString(), port);
    EXPECT_EQ(session.choice().agentParameters.value("exploration").toString(), "counter");
    EXPECT_TRUE(window.errorBanner()->message().isEmpty()) << window.errorBanner()->message().toStdString();
    EXPECT_FALSE(session.model()) << "the robot has no model";

    // Run: steps are counted as the robot makes them, and it moves (rewards are its measured travel).
    click(window, shown(kRun, "&Run"));
    std::set<int> states;
    ASSERT_TRUE(waitFor(
        [&] {
            states.insert(session.runner().snapshot().state);
            return steps(session) >= 20;
        },
        60000))
        << "remote mode made " << steps(session) << " steps";
    window.refreshNow();
    EXPECT_EQ(window.runControls()->stepText().section(' ', 0, 0), shown(kRun, "Step %1").section(' ', 0, 0));
    EXPECT_GE(states.size(), 3u) << "the robot's arm and hand moved through several cells";
    EXPECT_NE(session.runner().snapshot().cumulative, 0) << "the robot's encoder measured its travel";
    shoot(QStringLiteral("remote-mode"), nullptr);
    click(window, shown(kRun, "&Pause"));
    ASSERT_TRUE(waitFor([&] { return !session.runner().isRunning(); }, 20000));

    // Reset keeps the robot's port, and the run goes on from step 0.
    click(window, shown(kRun, "Rese&t"));
    ASSERT_TRUE(waitFor([&] { return steps(session) == 0; }, 10000));
    EXPECT_EQ(session.choice().environmentParameters.value("port").toString(), port);
    EXPECT_TRUE(window.errorBanner()->message().isEmpty()) << window.errorBanner()->message().toStdString();
    click(window, shown(kRun, "&Next iteration"));
    ASSERT_TRUE(waitFor([&] { return steps(session) == 1; }, 20000))
        << "no step after Reset: " << window.errorBanner()->message().toStdString();

    // nnapprox plans with a model: refused, with the reason in sight, and remote mode stays as it was.
    choose(setup.algorithmBox(), QStringLiteral("nnapprox"));
    EXPECT_EQ(session.choice().agentId, "qlearning");
    EXPECT_EQ(setup.algorithmBox()->currentData().toString(), "qlearning");
    EXPECT_EQ(setup.environmentBox()->currentData().toString(), "serial-crawler");
    const QString refusal = window.errorBanner()->message();
    EXPECT_TRUE(window.errorBanner()->isVisible());
    EXPECT_TRUE(refusal.contains(setup.algorithmBox()->itemText(setup.algorithmBox()->findData("nnapprox"))))
        << refusal.toStdString();
    EXPECT_TRUE(refusal.contains(setup.environmentBox()->itemText(setup.environmentBox()->findData("serial-crawler"))))
        << refusal.toStdString();
    shoot(QStringLiteral("nnapprox-refused"), nullptr);
    click(window, shown(kRun, "&Next iteration"));
    EXPECT_TRUE(waitFor([&] { return steps(session) == 2; }, 20000)) << "the robot's run goes on";
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window as a teacher uses it: the default start, learning the flat
// surface's optimal gait, one step at a time, pause, a parameter changed while
// learning runs, and a broken world file that changes nothing.
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/world/world_chooser.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, StartsAsTheClassroomDemoReadyToRun) {
    // The paper's own simulation: the reward-table crawler on flat.
    EXPECT_EQ(session->choice().environmentId, "crawler-table");
    EXPECT_EQ(session->choice().environmentParameters.value("table").toString(), "preset:flat");
    EXPECT_EQ(session->choice().agentId, "valueiteration");
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("gamma").toDouble(), 0.95);
    auto* gamma = qobject_cast<QDoubleSpinBox*>(window->setupPanel()->agentEditor()->editorFor("gamma"));
    ASSERT_NE(gamma, nullptr);
    EXPECT_DOUBLE_EQ(gamma->value(), 0.95);
    EXPECT_TRUE(gamma->toolTip().contains("0.95"));
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:flat");
    EXPECT_FALSE(runner().isRunning());
    EXPECT_EQ(window->runControls()->stepText(), "Step 0");
    EXPECT_TRUE(window->runControls()->runAction()->isEnabled());
}

TEST_F(GuiTest, FullSpeedReachesTheOptimalTenStepGaitAndTheViewShowsIt) {
    ScreenshotWriter driver(*window);
    ASSERT_TRUE(driver.runUntilCycleAverage(0.4, 60000)) << window->valueTable()->caption().toStdString();
    const ValueTableView& view = *window->valueTable();
    ASSERT_TRUE(view.hasCycle());
    EXPECT_EQ(view.cycle().cycle.length, 10);
    EXPECT_NEAR(view.cycle().cycle.averageReward, 0.4, 1e-6);
    EXPECT_EQ(view.cycle().states.size(), 10u);
    EXPECT_EQ(view.caption(), "Policy cycle ⊙: 10 steps, average reward 0.400 per step");

    // The rendered table: the ⊙'s black dot sits in exactly the ten cycle cells.
    const QImage image = window->valueTable()->grab().toImage();
    ASSERT_FALSE(image.isNull());
    int marked = 0;
    for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 5; ++col) {
            const QPointF dot = view.cycleMarkCentre(row, col);
            const bool black = qGray(image.pixel(dot.toPoint())) < 40;
            const bool onCycle = std::find(view.cycle().states.begin(), view.cycle().states.end(), row * 5 + col) !=
                                 view.cycle().states.end();
            EXPECT_EQ(black, onCycle) << "cell " << row << "," << col;
            marked += black;
        }
    }
    EXPECT_EQ(marked, 10);
}

TEST_F(GuiTest, NextIterationTakesExactlyOneStep) {
    for (int click = 1; click <= 3; ++click) {
        window->runControls()->nextAction()->trigger();
        settle();
        EXPECT_EQ(runner().snapshot().steps, click);
        EXPECT_EQ(window->runControls()->stepText(), QString("Step %1").arg(click));
    }
}

TEST_F(GuiTest, TheNKeyIsNextIteration) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_N);
    settle();
    EXPECT_EQ(runner().snapshot().steps, 1);
}

TEST_F(GuiTest, PauseStopsTheRun) {
    window->runControls()->fullSpeedAction()->trigger();
    ASSERT_TRUE(processUntil([this] { return runner().snapshot().steps > 1000; }, 10000));
    EXPECT_TRUE(window->runControls()->pauseAction()->isEnabled() || runner().isRunning());
    window->runControls()->pauseAction()->trigger();
    settle();
    const long long stopped = runner().snapshot().steps;
    processFor(200);
    EXPECT_FALSE(runner().isRunning());
    EXPECT_EQ(runner().snapshot().steps, stopped);
    EXPECT_EQ(window->runControls()->stepText(), QString("Step %1").arg(QLocale().toString(stopped)));
}

TEST_F(GuiTest, AnAgentParameterChangedWhileRunningAppliesBetweenSteps) {
    window->runCommands()->runTimed();
    window->runControls()->setDelayMs(1);
    ASSERT_TRUE(processUntil([this] { return runner().snapshot().steps > 20; }, 10000));
    window->setupPanel()->agentEditor()->setValue("epsilon", 0.5);
    EXPECT_TRUE(runner().isRunning());  // the change does not stop learning
    ASSERT_TRUE(processUntil([this] { return std::fabs(runner().snapshot().agent.epsilon - 0.5) < 1e-6; }, 10000));
    EXPECT_DOUBLE_EQ(session->choice().agentParameters.value("epsilon").toDouble(), 0.5);
    window->runCommands()->pause();
    settle();
}

TEST_F(GuiTest, AMalformedWorldFileShowsTheLoadersErrorAndKeepsTheRun) {
    window->runControls()->nextAction()->trigger();
    settle();
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.world.json");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "crawlerlab.world", "version": 1, "rows": 2, "cols": 2, "slip": "lots"})");
    file.close();
    QString loaderError;
    ASSERT_FALSE(loadWorld(path, &loaderError));

    EXPECT_FALSE(window->openWorld(path));
    EXPECT_EQ(window->errorBanner()->message(), loaderError);
    EXPECT_FALSE(window->errorBanner()->isHidden());
    // Nothing was lost: the same world, the same learned step, the chooser still on flat.
    EXPECT_EQ(session->choice().environmentParameters.value("table").toString(), "preset:flat");
    ASSERT_NE(session->model(), nullptr);
    EXPECT_EQ(session->model()->rows, 5);
    EXPECT_EQ(runner().snapshot().steps, 1);
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:flat");

    // A good world afterwards clears the banner.
    EXPECT_TRUE(window->openWorld("preset:cliff"));
    EXPECT_TRUE(window->errorBanner()->message().isEmpty());
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:cliff");
}

TEST_F(GuiTest, QLearningOffersTheQView) {
    ASSERT_TRUE(window->chooseAlgorithm("qlearning"));
    ScreenshotWriter(*window).runSteps(500);
    EXPECT_TRUE(window->valueTable()->hasQ());
    window->valueTable()->setShowQ(true);
    EXPECT_TRUE(window->valueTable()->showQ());
    EXPECT_FALSE(window->valueTable()->grab().isNull());
}

TEST_F(GuiTest, ADockChosenInTheViewMenuComesToTheFrontOfItsTabs) {
    // The robot link is tabbed behind the robot view at the first start: chosen, it is the one seen.
    ASSERT_FALSE(window->robotLinkDock()->isVisible());
    chooseMenu(*window, QStringLiteral("View"), QStringLiteral("Robot link"));
    ASSERT_TRUE(processUntil([&] { return window->robotLinkDock()->isVisible(); }, 3000));
    processFor(100);
    EXPECT_FALSE(window->robotLinkDock()->visibleRegion().isEmpty()) << "behind the Robot tab";
    EXPECT_TRUE(window->robotDock()->visibleRegion().isEmpty()) << "still in front";
    // And the robot view, chosen again after being closed, comes back in front of the link.
    window->robotDock()->close();
    chooseMenu(*window, QStringLiteral("View"), QStringLiteral("Robot"));
    processFor(100);
    EXPECT_FALSE(window->robotDock()->visibleRegion().isEmpty());
}

TEST(MainWindowStart, ABadWorldOrAlgorithmOnTheCommandLineStillOpensTheDemo) {
    LearningSession session(QStringList{inTreePluginDir()});
    MainWindow window(session);
    EXPECT_FALSE(window.startDefault("no-such-file.world.json", "no-such-algorithm"));
    EXPECT_TRUE(session.isStarted());
    EXPECT_EQ(session.choice().environmentParameters.value("table").toString(), "preset:flat");
    EXPECT_EQ(session.choice().agentId, "valueiteration");
    EXPECT_TRUE(window.errorBanner()->message().contains("no-such-file.world.json"))
        << window.errorBanner()->message().toStdString();
}

// File → Open recent names each file's folder too: two worlds of the same name (the teacher's, a student's)
// read alike without it.
TEST_F(GuiTest, TheRecentFilesNameTheirFolders) {
    const QTemporaryDir teacher, student;
    const QByteArray world = R"({"format": "crawlerlab.world", "version": 1, "name": "line", "rows": 1, "cols": 2,
        "map": ["S."], "edges": "block", "slip": 0, "rewards": {"up": [[0, 0]], "down": [[0, 0]],
        "left": [[0, 0]], "right": [[0, 1]]}})";
    QStringList paths;
    for (const QTemporaryDir* dir : {&teacher, &student}) {
        paths << dir->filePath(QStringLiteral("rough.world.json"));
        QFile file(paths.last());
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(world);
    }
    for (QAction* action : window->recentMenu()->actions())
        if (action->text() == QLatin1String("&Clear the list") && action->isEnabled()) action->trigger();
    for (const QString& path : paths)
        ASSERT_TRUE(window->openFile(path)) << window->errorBanner()->message().toStdString();
    const QList<QAction*> entries = window->recentMenu()->actions();
    ASSERT_GE(entries.size(), 2);
    // The newest first.
    EXPECT_EQ(entries[0]->text(), QStringLiteral("&1 rough.world.json — ") + QDir::toNativeSeparators(student.path()));
    EXPECT_EQ(entries[1]->text(), QStringLiteral("&2 rough.world.json — ") + QDir::toNativeSeparators(teacher.path()));
    EXPECT_EQ(entries[1]->toolTip(), QDir::toNativeSeparators(paths[0]));
    EXPECT_TRUE(window->recentMenu()->toolTipsVisible());
}

}  // namespace crawlerlab::gui::testing

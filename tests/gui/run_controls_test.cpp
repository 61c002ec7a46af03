// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The run controls beyond a single step: Space toggles a timed run, Reset
// repeats a seeded run exactly, a choice parameter starts learning over, and
// an episodic world counts its episodes.
#include "app/gui/run/run_controls.h"

#include <QAction>
#include <QMessageBox>
#include <QSpinBox>
#include <QTest>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/screenshot_writer.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, SpaceStartsATimedRunAndSpaceAgainPausesIt) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    window->runControls()->setDelayMs(5);
    QTest::keyClick(window.get(), Qt::Key_Space);
    ASSERT_TRUE(processUntil([this] { return runner().snapshot().steps >= 3; }, 10000));
    EXPECT_TRUE(runner().isRunning());
    EXPECT_TRUE(window->runControls()->pauseAction()->isEnabled());
    QTest::keyClick(window.get(), Qt::Key_Space);
    settle();
    EXPECT_FALSE(runner().isRunning());
}

// R after a long run asks first, as another world does: Keep learning keeps every step, Start over starts over.
TEST_F(GuiTest, ResetAsksBeforeItDiscardsALongRun) {
    ScreenshotWriter(*window).runSteps(MainWindow::kAskBeforeResetSteps);
    window->refreshNow();
    QString asked, text;
    whenDialogOpens([&](QWidget* dialog) {
        asked = dialog->objectName();
        if (auto* box = qobject_cast<QMessageBox*>(dialog)) text = box->text();
        click(*dialog, QStringLiteral("Keep learning"));
    });
    QTest::keyClick(window.get(), Qt::Key_R);
    EXPECT_EQ(asked, "resetRunPrompt");
    EXPECT_EQ(text, "Start over with seed 1? The 100,000 steps learned so far are discarded.");
    EXPECT_EQ(runner().snapshot().steps, MainWindow::kAskBeforeResetSteps) << "Keep learning lost the run";
    asked.clear();
    whenDialogOpens([&](QWidget* dialog) {
        asked = dialog->objectName();
        click(*dialog, QStringLiteral("Start over"));
    });
    QTest::mouseClick(buttonNamed(*window, QStringLiteral("Reset")), Qt::LeftButton);
    EXPECT_EQ(asked, "resetRunPrompt");
    EXPECT_EQ(runner().snapshot().steps, 0);
}

// R during a run at full speed pauses it while it asks: the count in the question is the one discarded (it
// showed 2,351,728 steps while 5,317,616 were done and counting), and Keep learning goes on at full speed.
TEST_F(GuiTest, ResetPausesARunAtFullSpeedWhileItAsks) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_F);
    ASSERT_TRUE(processUntil([this] { return runner().snapshot().steps >= MainWindow::kAskBeforeResetSteps; }, 30000));
    QString text;
    bool learningWhileAsked = true;
    long long stepsWhileAsked = -1;
    whenDialogOpens([&](QWidget* dialog) {
        if (auto* box = qobject_cast<QMessageBox*>(dialog)) text = box->text();
        learningWhileAsked = runner().isLearning();
        stepsWhileAsked = runner().snapshot().steps;
        click(*dialog, QStringLiteral("Keep learning"));
    });
    QTest::keyClick(window.get(), Qt::Key_R);
    EXPECT_FALSE(learningWhileAsked);
    EXPECT_EQ(
        text,
        QStringLiteral("Start over with seed 1? The %L1 steps learned so far are discarded.").arg(stepsWhileAsked));
    EXPECT_TRUE(runner().isLearning());
    EXPECT_TRUE(window->runCommands()->isFullSpeed());
    ASSERT_TRUE(processUntil([&] { return runner().snapshot().steps > stepsWhileAsked; }, 10000));
    runner().pause();
    settle();
}

TEST_F(GuiTest, ResetWithTheSameSeedRepeatsTheRun) {
    window->setupPanel()->seedBox()->setValue(7);
    window->runControls()->resetAction()->trigger();
    ScreenshotWriter driver(*window);
    driver.runSteps(300);
    const std::vector<core::Value> first = runner().snapshot().agent.values;
    window->runControls()->resetAction()->trigger();
    window->refreshNow();
    EXPECT_EQ(runner().snapshot().steps, 0);
    EXPECT_EQ(window->runControls()->stepText(), "Step 0");
    driver.runSteps(300);
    EXPECT_EQ(runner().snapshot().agent.values, first);
    EXPECT_EQ(session->choice().seed, 7u);
}

TEST_F(GuiTest, AChoiceParameterStartsLearningOver) {
    ASSERT_TRUE(window->chooseAlgorithm("qlearning"));
    ScreenshotWriter(*window).runSteps(100);
    ASSERT_TRUE(window->setupPanel()->agentEditor()->editorFor("variant"));
    window->setupPanel()->agentEditor()->setValue("variant", "sarsa");
    window->refreshNow();
    EXPECT_EQ(session->choice().agentParameters.value("variant").toString(), "sarsa");
    EXPECT_EQ(runner().snapshot().steps, 0);
}

TEST_F(GuiTest, AnEpisodicWorldCountsEpisodes) {
    ASSERT_TRUE(window->openWorld("preset:cliff"));
    ASSERT_TRUE(window->chooseAlgorithm("qlearning"));
    ScreenshotWriter(*window).runSteps(5000);
    EXPECT_GT(runner().snapshot().episodes, 0);
    EXPECT_EQ(window->runControls()->episodeText(), QString("Episode %1").arg(runner().snapshot().episodes));
}

}  // namespace crawlerlab::gui::testing

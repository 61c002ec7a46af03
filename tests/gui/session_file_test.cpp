// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Session files: save a whole setup with its learned tables, reopen it in a
// new window, compare; a malformed session shows its error and loses nothing.
#include "app/gui/session/session_file.h"

#include <QElapsedTimer>
#include <QFile>
#include <QSpinBox>
#include <QTemporaryDir>

#include "app/gui/robot/robot_view.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/session/session_files.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/world/world_document.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, ASessionSavedAndReopenedRestoresSetupWorldAndLearnedTables) {
    window->setupPanel()->seedBox()->setValue(5);
    window->runControls()->resetAction()->trigger();
    window->worldDocument()->setReward(4, 4, core::Up, 2.5);
    ScreenshotWriter(*window).runSteps(400);
    const RunSnapshot before = runner().snapshot();
    QTemporaryDir dir;
    const QString path = dir.filePath("lesson.session.json");
    ASSERT_TRUE(window->sessionFiles()->saveTo(path)) << window->errorBanner()->message().toStdString();

    LearningSession other(QStringList{inTreePluginDir()});
    MainWindow reopened(other);
    ASSERT_TRUE(reopened.startDefault("preset:cliff", "qlearning"));
    ASSERT_TRUE(reopened.openSession(path)) << reopened.errorBanner()->message().toStdString();
    EXPECT_EQ(other.choice().environmentId, "crawler-table");
    EXPECT_EQ(other.choice().agentId, "valueiteration");
    EXPECT_EQ(other.choice().agentParameters, session->choice().agentParameters);
    EXPECT_EQ(other.choice().seed, 5u);
    EXPECT_EQ(reopened.setupPanel()->seedBox()->value(), 5);
    ASSERT_TRUE(other.choice().world);
    EXPECT_FLOAT_EQ(other.model()->reward(4, 4, core::Up), 2.5f);
    EXPECT_EQ(reopened.worldDocument()->world(), window->worldDocument()->world());
    const AgentSnapshot tables = other.runner().snapshot().agent;
    EXPECT_EQ(tables.values, before.agent.values);
    EXPECT_EQ(tables.rewards, before.agent.rewards);
    EXPECT_EQ(tables.visited, before.agent.visited);
    EXPECT_EQ(reopened.runControls()->stepText(), QString("Step %1").arg(before.steps));

    // Saved again from the reopened window: the same file.
    const QString again = dir.filePath("again.session.json");
    ASSERT_TRUE(reopened.sessionFiles()->saveTo(again));
    QFile a(path), b(again);
    ASSERT_TRUE(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    EXPECT_EQ(a.readAll(), b.readAll());
}

TEST_F(GuiTest, QLearningTablesComeBackFromASession) {
    ASSERT_TRUE(window->chooseAlgorithm("qlearning"));
    ScreenshotWriter(*window).runSteps(800);
    const AgentSnapshot before = runner().snapshot().agent;
    QTemporaryDir dir;
    const QString path = dir.filePath("q.session.json");
    ASSERT_TRUE(window->sessionFiles()->saveTo(path));
    window->runControls()->resetAction()->trigger();
    ASSERT_TRUE(window->openSession(path)) << window->errorBanner()->message().toStdString();
    EXPECT_EQ(runner().snapshot().agent.q, before.q);
    EXPECT_EQ(runner().snapshot().agent.visited, before.visited);
}

// The robot dock's caption counts on from the session's step, grouped, as the run controls do.
TEST_F(GuiTest, TheRobotDockShowsTheReopenedSessionsStep) {
    ASSERT_TRUE(window->chooseAlgorithm("qlearning"));
    ScreenshotWriter(*window).runSteps(1500);
    QTemporaryDir dir;
    const QString path = dir.filePath("q.session.json");
    ASSERT_TRUE(window->sessionFiles()->saveTo(path));
    window->runControls()->resetAction()->trigger();
    settle();
    EXPECT_EQ(window->robotView()->caption(), QStringLiteral("step 0"));
    ASSERT_TRUE(window->openSession(path)) << window->errorBanner()->message().toStdString();
    settle();
    EXPECT_EQ(window->robotView()->caption(), QStringLiteral("step 1,500"));
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTest::keyClick(window.get(), Qt::Key_N);
    settle();
    EXPECT_EQ(window->robotView()->caption(), QStringLiteral("step 1,501"));
}

// The neural V-function's network is not in a session's tables: saving says so, and reopening starts it from step
// 0 rather than showing the saved step count for an untrained network.
TEST_F(GuiTest, ASessionOfTheNeuralVFunctionSaysItsNetworkIsNotSavedAndStartsFromStepZero) {
    choose(window->setupPanel()->algorithmBox(), QStringLiteral("nnapprox"));
    ASSERT_EQ(session->choice().agentId, "nnapprox");
    window->activateWindow();  // back from the box's list, as after a click on the window
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    // One N per step, each after the last has finished: Next is disabled while a step runs (an iteration of the
    // network's training is slow in the sanitizer build, and a second N then fell on the disabled action).
    // A key that still fell on a busy moment is pressed again, never once the step count is reached.
    for (int i = 1; i <= 3; ++i) {
        QElapsedTimer sincePress;
        const bool reached = waitFor(
            [&] {
                const bool idle = !runner().isRunning();
                if (idle && runner().snapshot().steps == i) return true;
                // A second or more after the last press, so that a step on its way is not asked for twice.
                if (idle && runner().snapshot().steps < i && (!sincePress.isValid() || sincePress.elapsed() > 1000)) {
                    QTest::keyClick(window.get(), Qt::Key_N);
                    sincePress.start();
                }
                return false;
            },
            20000);
        ASSERT_TRUE(reached) << "step " << i << ", at " << runner().snapshot().steps;
    }
    QTemporaryDir dir;
    const QString path = dir.filePath("nn.session.json");
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, path); });
    chooseMenu(*window, QStringLiteral("&File"), QStringLiteral("Save sess&ion…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(path); }, 10000));
    const QString saved = window->errorBanner()->message();
    EXPECT_TRUE(saved.contains(QStringLiteral("without what Neural V-function learned"))) << saved.toStdString();
    EXPECT_TRUE(saved.contains(QStringLiteral("learning starts again from step 0"))) << saved.toStdString();

    // Value iteration's V comes back: saved without a word of warning.
    ASSERT_TRUE(window->chooseAlgorithm("valueiteration"));
    QTest::keyClick(window.get(), Qt::Key_N);
    ASSERT_TRUE(waitFor([&] { return runner().snapshot().steps == 1 && !runner().isRunning(); }, 20000));
    window->errorBanner()->dismiss();
    ASSERT_TRUE(window->sessionFiles()->saveTo(dir.filePath("vi.session.json")));
    EXPECT_TRUE(window->errorBanner()->message().isEmpty()) << window->errorBanner()->message().toStdString();

    EXPECT_FALSE(window->openSession(path));
    EXPECT_EQ(session->choice().agentId, "nnapprox");
    const QString reopened = window->errorBanner()->message();
    EXPECT_TRUE(reopened.contains(QStringLiteral("not what Neural V-function learned in the 3 steps saved")))
        << reopened.toStdString();
    settle();
    EXPECT_EQ(window->runControls()->stepText(), QStringLiteral("Step 0"));
    QTest::keyClick(window.get(), Qt::Key_N);
    ASSERT_TRUE(waitFor([&] { return runner().snapshot().steps == 1 && !runner().isRunning(); }, 20000));
    settle();
    EXPECT_EQ(window->runControls()->stepText(), QStringLiteral("Step 1"));
}

TEST_F(GuiTest, AMalformedSessionShowsTheErrorAndLosesNothing) {
    window->worldDocument()->setReward(0, 0, core::Right, 6);
    ScreenshotWriter(*window).runSteps(10);
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.session.json");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "crawlerlab.session", "version": 1, "environment": {"plugin": "gridworld"},
                  "algorithm": {"plugin": "valueiteration"}, "tables": {"values": [1, "x"]}})");
    file.close();
    EXPECT_FALSE(window->openSession(path));
    EXPECT_TRUE(window->errorBanner()->message().contains("tables.values[1]"))
        << window->errorBanner()->message().toStdString();
    EXPECT_EQ(runner().snapshot().steps, 10);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_FLOAT_EQ(session->model()->reward(0, 0, core::Right), 6.0f);
    EXPECT_FALSE(window->openSession(dir.filePath("missing.session.json")));
    EXPECT_TRUE(window->errorBanner()->message().contains("missing.session.json"));
}

TEST(SessionFile, RoundTripsThroughJson) {
    SessionFile file;
    file.choice.environmentId = "crawler";
    file.choice.environmentParameters = {{"surface", "snow"}};
    file.choice.agentId = "qlearning";
    file.choice.agentParameters = {{"alpha", 0.25}, {"variant", "sarsa"}};
    file.choice.seed = 9;
    file.steps = 123;
    file.tables.q = {0.1f, -2.5f, 3.0f, 0.0f};
    file.tables.visited = {5};
    QString error;
    const std::optional<SessionFile> back = parseSession(sessionToJson(file), "test", &error);
    ASSERT_TRUE(back) << error.toStdString();
    EXPECT_EQ(back->choice.environmentParameters, file.choice.environmentParameters);
    EXPECT_EQ(back->choice.agentParameters.value("variant"), "sarsa");
    EXPECT_EQ(back->choice.seed, 9u);
    EXPECT_EQ(back->steps, 123);
    EXPECT_EQ(back->tables.q, file.tables.q);
    EXPECT_EQ(back->tables.visited, file.tables.visited);
    EXPECT_FALSE(parseSession("[]", "x", &error));
    EXPECT_TRUE(error.contains("format"));
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The world that learns is the world the window names: after `--world FILE` and a kind chosen and chosen back,
// the World box, the title and the editor still show that file, and it is what learns; a saved copy of a preset
// keeps the preset's name and description, which the user may edit. Changing the world while learning runs asks
// first, and an edit on its way to the run is not a run. Driven with clicks and keys (tests/gui/lesson_driver.h).
#include <QDir>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QThread>
#include <cmath>

#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
const QString kTable = QStringLiteral("table");

/** Clicks Full speed, waits for the greedy cycle's average reward to reach `expected`, and pauses. */
::testing::AssertionResult learnsGait(MainWindow& window, LearningSession& session, double expected) {
    QAbstractButton* full = buttonNamed(window, QStringLiteral("&Full speed"));
    if (!full) return ::testing::AssertionFailure() << "no Full speed button";
    QTest::mouseClick(full, Qt::LeftButton);
    const bool reached = waitFor(
        [&] {
            window.refreshNow();
            return window.valueTable()->hasCycle() &&
                   std::fabs(window.valueTable()->cycle().cycle.averageReward - expected) < 1e-3;
        },
        30000);
    QTest::mouseClick(buttonNamed(window, QStringLiteral("&Pause")), Qt::LeftButton);
    waitFor([&] { return !session.runner().isRunning(); }, 10000);
    if (reached) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << window.valueTable()->caption().toStdString();
}
}  // namespace

TEST_F(GuiTest, TheWorldBoxTitleAndEditorNameTheWorldThatLearnsAfterAnotherKindAndBack) {
    QTemporaryDir dir;
    const QString path = dir.filePath("my-rough.world.json");
    std::optional<World> rough = loadWorld(QStringLiteral("preset:rough"), nullptr);
    ASSERT_TRUE(rough);
    rough->name = QStringLiteral("My rough floor");
    ASSERT_TRUE(saveWorld(*rough, path, nullptr));

    // As `crawlerlab --world my-rough.world.json` starts.
    ASSERT_TRUE(window->startDefault(path, QStringLiteral("valueiteration")));
    ASSERT_EQ(session->choice().environmentParameters.value(kTable).toString(), path);

    // Kind → the kinematic crawler, and back to the reward-table crawler, in the Kind box.
    choose(window->setupPanel()->environmentBox(), QStringLiteral("crawler"));
    ASSERT_EQ(session->choice().environmentId, "crawler");
    EXPECT_FALSE(window->setupPanel()->worldChooser()->isEnabled()) << "the kinematic crawler has no world file";
    choose(window->setupPanel()->environmentBox(), QStringLiteral("crawler-table"));
    ASSERT_EQ(session->choice().environmentId, "crawler-table");

    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), path);
    EXPECT_EQ(session->choice().environmentParameters.value(kTable).toString(), path);
    EXPECT_EQ(session->model()->rewards, rough->rewards) << "the file learns, not flat";
    EXPECT_EQ(window->worldDocument()->world().rewards, rough->rewards);
    EXPECT_EQ(window->worldEditor()->nameEdit()->text(), "My rough floor");
    EXPECT_TRUE(window->windowTitle().startsWith("My rough floor (my-rough.world.json)"))
        << window->windowTitle().toStdString();
    // The rough surface's optimal gait pays 4/7 per step (the paper's Figure 10); flat's would be 0.4.
    EXPECT_TRUE(learnsGait(*window, *session, 4.0 / 7));
}

TEST_F(GuiTest, ASavedCopyOfAPresetKeepsItsNameAndDescriptionAndTheUserEditsBoth) {
    const std::optional<World> flat = loadWorld(QStringLiteral("preset:flat"), nullptr);
    ASSERT_TRUE(flat);
    ASSERT_FALSE(flat->name.isEmpty());
    ASSERT_FALSE(flat->description.isEmpty());
    EXPECT_EQ(window->worldEditor()->nameEdit()->text(), flat->name);
    EXPECT_EQ(window->worldEditor()->descriptionEdit()->text(), flat->description);

    QTemporaryDir dir;
    const QString path = dir.filePath("copy.world.json");
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, path); });
    chooseMenu(*window, QStringLiteral("&File"), QStringLiteral("Save world &as…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(path); }, 10000));
    std::optional<World> saved = loadWorld(path, nullptr);
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->name, flat->name);
    EXPECT_EQ(saved->description, flat->description);

    // Both are the user's to change: typed into their fields, then saved with Ctrl+S.
    typeInto(window->worldEditor()->nameEdit(), QStringLiteral("Our flat floor"));
    typeInto(window->worldEditor()->descriptionEdit(), QStringLiteral("Flat, measured in room 4"));
    EXPECT_TRUE(window->windowTitle().startsWith("Our flat floor")) << window->windowTitle().toStdString();
    EXPECT_TRUE(window->isWindowModified());
    chooseMenu(*window, QStringLiteral("&File"), QStringLiteral("&Save world"));
    ASSERT_TRUE(waitFor([&] { return !window->isWindowModified(); }, 5000));
    saved = loadWorld(path, nullptr);
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->name, "Our flat floor");
    EXPECT_EQ(saved->description, "Flat, measured in room 4");
    EXPECT_EQ(saved->rewards, flat->rewards);
}

TEST_F(GuiTest, ChangingTheWorldWhileLearningRunsAsksFirst) {
    QTest::mouseClick(buttonNamed(*window, QStringLiteral("&Run")), Qt::LeftButton);
    ASSERT_TRUE(waitFor([&] { return runner().snapshot().steps >= 2; }, 10000));

    // "Keep learning": the run goes on, on flat, and the World box says flat again.
    QString asked;
    whenDialogOpens([&](QWidget* dialog) {
        asked = dialog->objectName();
        click(*dialog, QStringLiteral("Keep learning"));
    });
    choose(window->setupPanel()->worldChooser(), QStringLiteral("preset:rough"));
    EXPECT_EQ(asked, "discardRunPrompt");
    EXPECT_TRUE(runner().isLearning());
    EXPECT_EQ(session->choice().environmentParameters.value(kTable).toString(), "preset:flat");
    EXPECT_EQ(window->setupPanel()->worldChooser()->currentSource(), "preset:flat");

    // "Start over": rough learns from step 0.
    asked.clear();
    whenDialogOpens([&](QWidget* dialog) {
        asked = dialog->objectName();
        click(*dialog, QStringLiteral("Start over"));
    });
    choose(window->setupPanel()->worldChooser(), QStringLiteral("preset:rough"));
    EXPECT_EQ(asked, "discardRunPrompt");
    EXPECT_EQ(session->choice().environmentParameters.value(kTable).toString(), "preset:rough");
    EXPECT_LT(runner().snapshot().steps, 2);
}

TEST_F(GuiTest, AnEditOnItsWayToTheRunIsNotARunToDiscard) {
    // An edit or a parameter is a task the runner does between two steps; while it is under way the runner is
    // busy, but nothing is learning that a new world would discard, and no question may wait for an answer.
    runner().post([](Stepper&) { QThread::msleep(300); });
    ASSERT_TRUE(runner().isRunning());
    EXPECT_FALSE(runner().isLearning());
    bool asked = false;
    QTimer::singleShot(100, [&] {
        if (QWidget* dialog = QApplication::activeModalWidget()) {
            asked = true;
            dialog->close();
        }
    });
    EXPECT_TRUE(window->openWorld(QStringLiteral("preset:rough")));
    processFor(150);
    EXPECT_FALSE(asked);
}

}  // namespace crawlerlab::gui::testing

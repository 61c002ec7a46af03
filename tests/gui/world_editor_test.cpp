// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The reward editor: a reward typed in place changes the World and the
// running environment's model; undo and redo take it back and forth; a brush
// paints cells and a structural edit starts learning over on the edited world.
#include <QComboBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>
#include <chrono>
#include <memory>
#include <thread>

#include "app/gui/window/screenshot_writer.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_grid_editor.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
// The running environment's own model, read between two steps on the runner's thread.
World runningModel(Runner& runner) {
    World model;
    runner.post([&model](Stepper& stepper) { model = *stepper.environment().model(); });
    runner.waitForIdle();
    return model;
}
}  // namespace

TEST_F(GuiTest, ARewardTypedInPlaceChangesTheRunningWorldAndUndoRedoTakeItBackAndForth) {
    WorldGridEditor& grid = *window->worldEditor()->grid();
    const double before = window->worldDocument()->world().reward(1, 2, core::Right);
    ASSERT_NE(before, 7.5);
    // Click the right triangle of cell (1, 2), type a number, Enter.
    QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.slotCentre(1, 2, core::Right).toPoint());
    EXPECT_EQ(grid.selectedRow(), 1);
    EXPECT_EQ(grid.selectedCol(), 2);
    EXPECT_EQ(grid.selectedAction(), int(core::Right));
    // The first digit opens the in-place editor, which takes the rest.
    QTest::keyClick(&grid, Qt::Key_7);
    ASSERT_TRUE(grid.isEditing());
    QTest::keyClicks(grid.inPlaceEditor(), ".5");
    QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Return);
    EXPECT_FALSE(grid.isEditing());

    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(1, 2, core::Right), 7.5f);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_FLOAT_EQ(session->model()->reward(1, 2, core::Right), 7.5f);
    EXPECT_FLOAT_EQ(runningModel(runner()).reward(1, 2, core::Right), 7.5f);

    window->worldDocument()->undoStack()->undo();
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(1, 2, core::Right), before);
    EXPECT_FLOAT_EQ(runningModel(runner()).reward(1, 2, core::Right), before);
    EXPECT_FALSE(window->isWindowModified());  // back at the loaded world

    window->worldDocument()->undoStack()->redo();
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(1, 2, core::Right), 7.5f);
    EXPECT_FLOAT_EQ(runningModel(runner()).reward(1, 2, core::Right), 7.5f);
}

// The window owns its document: a modifiedChanged() sent from ~WorldDocument reached MainWindow::updateTitle
// on a window already destroyed down to QWidget (UBSan's downcast report in every test that left an edit).
TEST(WorldDocumentLifetime, DestroyingAModifiedDocumentSendsNoLastModifiedChanged) {
    auto document = std::make_unique<WorldDocument>();
    QString error;
    ASSERT_TRUE(document->loadPreset(QStringLiteral("cliff"), &error)) << error.toStdString();
    ASSERT_TRUE(document->isModified());
    QSignalSpy spy(document.get(), &WorldDocument::modifiedChanged);
    document.reset();
    EXPECT_EQ(spy.count(), 0);
}

TEST_F(GuiTest, CtrlZAndCtrlShiftZUndoAndRedo) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    window->worldDocument()->setReward(0, 0, core::Right, 3);
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(0, 0, core::Right), session->model()->reward(0, 0, 3));
    EXPECT_NE(window->worldDocument()->world().reward(0, 0, core::Right), 3.0f);
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(0, 0, core::Right), 3.0f);
}

TEST_F(GuiTest, KeyboardNavigationMovesBetweenCellsAndSlots) {
    WorldGridEditor& grid = *window->worldEditor()->grid();
    grid.select(0, 0, core::Up);
    grid.setFocus();
    QTest::keyClick(&grid, Qt::Key_Down);
    QTest::keyClick(&grid, Qt::Key_Right);
    QTest::keyClick(&grid, Qt::Key_Left, Qt::ControlModifier);
    EXPECT_EQ(grid.selectedRow(), 1);
    EXPECT_EQ(grid.selectedCol(), 1);
    EXPECT_EQ(grid.selectedAction(), int(core::Left));
    QTest::keyClick(&grid, Qt::Key_Return);
    ASSERT_TRUE(grid.isEditing());
    grid.inPlaceEditor()->setText("-2");
    QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Escape);  // cancelled: nothing changes
    EXPECT_FALSE(window->worldDocument()->isModified());
}

// A reward typed with the decimal comma, as German writes it, is that reward (a C-locale validator refused the
// comma: "2,5" became 25); so is one with the point, and one in scientific notation.
TEST_F(GuiTest, ARewardTypedInPlaceTakesTheCommaThePointAndAnExponent) {
    WorldGridEditor& grid = *window->worldEditor()->grid();
    const auto typeReward = [&](int row, int col, Qt::Key first, const QString& rest) {
        QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.slotCentre(row, col, core::Left).toPoint());
        QTest::keyClick(&grid, first);
        ASSERT_TRUE(grid.isEditing());
        QTest::keyClicks(grid.inPlaceEditor(), rest);
        QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Return);
    };
    typeReward(1, 1, Qt::Key_2, ",5");
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(1, 1, core::Left), 2.5f);
    typeReward(2, 2, Qt::Key_Minus, "0.75");
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(2, 2, core::Left), -0.75f);
    typeReward(3, 3, Qt::Key_1, "e-3");
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(3, 3, core::Left), 0.001f);
}

TEST_F(GuiTest, AWallBrushIsAStructuralEditThatRestartsOnTheEditedWorld) {
    ScreenshotWriter(*window).runSteps(20);
    WorldGridEditor& grid = *window->worldEditor()->grid();
    grid.setBrush(core::CellKind::Wall);
    QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.cellRect(4, 4).center().toPoint());
    EXPECT_EQ(window->worldDocument()->world().cells[24], core::CellKind::Wall);
    ASSERT_TRUE(session->choice().world);
    EXPECT_EQ(session->model()->cells[24], core::CellKind::Wall);
    EXPECT_EQ(runningModel(runner()).cells[24], core::CellKind::Wall);
    EXPECT_EQ(runner().snapshot().steps, 0);  // learning started over

    window->worldDocument()->resize(6, 7);
    EXPECT_EQ(session->rows(), 6);
    EXPECT_EQ(session->cols(), 7);
    window->worldDocument()->undoStack()->undo();
    EXPECT_EQ(session->rows(), 5);
    EXPECT_EQ(session->model()->cells[24], core::CellKind::Wall);
}

// An edit on its way to the agent keeps the runner busy for a moment; that is no run. A structural edit made
// then (a reward, then the slip, quickly) must not start learning, nor Space pause a run that is not there.
// (Found under AddressSanitizer, where the first edit's task is slow: the window then started a timed run.)
TEST_F(GuiTest, AnEditWhileTheLastOneIsOnItsWayStartsNoRun) {
    const auto slowTask = [this] {
        runner().post([](Stepper&) { std::this_thread::sleep_for(std::chrono::milliseconds(200)); });
    };
    slowTask();
    ASSERT_TRUE(runner().isRunning());
    window->worldDocument()->setSlip(0.1);
    EXPECT_FALSE(runner().isLearning());
    settle();
    EXPECT_EQ(runner().snapshot().steps, 0);

    slowTask();
    QTest::keyClick(window.get(), Qt::Key_Space);
    EXPECT_TRUE(runner().isLearning()) << "Space while an edit is on its way runs";
    runner().pause();
    settle();
}

TEST_F(GuiTest, APresetLoadsIntoTheEditorAsOneUndoableEdit) {
    WorldEditorPanel& panel = *window->worldEditor();
    panel.presetBox()->setCurrentText("cliff");
    ASSERT_TRUE(window->worldDocument()->loadPreset("cliff", nullptr));
    EXPECT_EQ(session->rows(), window->worldDocument()->world().rows);
    EXPECT_EQ(panel.rowsBox()->value(), window->worldDocument()->world().rows);
    window->worldDocument()->undoStack()->undo();
    EXPECT_EQ(session->rows(), 5);
}

}  // namespace crawlerlab::gui::testing

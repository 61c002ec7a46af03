// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The reward grid with a triangle selected takes what is typed as a field does: letters never drive the run
// ("nan" pressed N, "inf" F), Escape gives the keys back; and a reward beyond the float range is refused with
// the world file loader's words instead of being stored as infinity.
#include <QLineEdit>
#include <QTest>

#include "app/gui/run/value_table_view.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_grid_editor.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, LettersTypedOnASelectedTriangleNeverDriveTheRunAndEscapeGivesTheKeysBack) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    WorldGridEditor& grid = *window->worldEditor()->grid();
    QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.slotCentre(0, 1, core::Right).toPoint());
    ASSERT_TRUE(grid.hasFocus());
    QTest::keyClicks(&grid, QStringLiteral("nan inf"));
    processFor(100);
    EXPECT_EQ(runner().snapshot().steps, 0);
    EXPECT_FALSE(runner().isRunning());
    EXPECT_TRUE(window->errorBanner()->message().isEmpty()) << window->errorBanner()->message().toStdString();
    // Escape: the keys are the run's again; N is Next iteration.
    QTest::keyClick(&grid, Qt::Key_Escape);
    EXPECT_FALSE(grid.hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_N);
    settle();
    EXPECT_EQ(runner().snapshot().steps, 1);
}

TEST_F(GuiTest, ARewardBeyondTheFloatRangeIsRefusedWithTheLoadersWords) {
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    WorldGridEditor& grid = *window->worldEditor()->grid();
    const float before = window->worldDocument()->world().reward(0, 1, core::Right);
    QTest::mouseClick(&grid, Qt::LeftButton, {}, grid.slotCentre(0, 1, core::Right).toPoint());
    QTest::keyClick(&grid, Qt::Key_1);
    ASSERT_TRUE(grid.isEditing());
    QTest::keyClicks(grid.inPlaceEditor(), QStringLiteral("e39"));
    QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Return);
    EXPECT_EQ(window->errorBanner()->message().toStdString(),
              "rewards.right[0][1]: expected a finite number (at most 3.4e38 in size), got 1e39");
    EXPECT_TRUE(grid.isEditing());  // open, to be corrected
    EXPECT_EQ(window->worldDocument()->world().reward(0, 1, core::Right), before);
    // The largest float is a reward a world file may hold: taken.
    grid.inPlaceEditor()->selectAll();
    QTest::keyClicks(grid.inPlaceEditor(), QStringLiteral("-3.4e38"));
    QTest::keyClick(grid.inPlaceEditor(), Qt::Key_Return);
    EXPECT_FALSE(grid.isEditing());
    EXPECT_FLOAT_EQ(window->worldDocument()->world().reward(0, 1, core::Right), -3.4e38f);
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The reward editor's grid on a projector's 1024x768: the kinematic crawler's computed table (read-only) is seen
// whole with numbers that neither overlap nor shrink below 9 pixels, and the number typed into a triangle gets a
// field large enough to read "-12.75" in.
#include <QDockWidget>
#include <QFontMetricsF>
#include <QLineEdit>
#include <QScrollArea>
#include <QTest>

#include "app/gui/painting/world_grid_painting.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_grid_editor.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {
namespace {

// The 1024x768 projector less a window manager's frame.
const QSize kProjectorWindow(1016, 728);

/** The part of `widget` seen through the editor dock's scroll area, in `widget`'s coordinates. */
QRect seenPart(QWidget* widget, QDockWidget* dock) {
    auto* area = qobject_cast<QScrollArea*>(dock->widget());
    if (!area) return widget->rect();
    const QRect viewport(widget->mapFrom(area->viewport(), QPoint(0, 0)), area->viewport()->size());
    return viewport.intersected(widget->rect());
}

TEST_F(GuiTest, TheKinematicCrawlersReadOnlyTableIsSeenWholeAtAProjectorsSize) {
    ASSERT_TRUE(window->chooseCrawler(QStringLiteral("carpet")));
    window->resize(kProjectorWindow);
    processFor(200);
    WorldGridEditor* grid = window->worldEditor()->grid();
    const World& world = window->worldDocument()->world();
    ASSERT_EQ(world.rows, 5);
    const QRect seen = seenPart(grid, window->editorDock());
    const QRectF last = grid->cellRect(world.rows - 1, world.cols - 1);
    EXPECT_TRUE(seen.contains(last.bottomRight().toPoint() - QPoint(1, 1)))
        << "the last cell ends at " << last.right() << "," << last.bottom() << ", the dock shows up to " << seen.right()
        << "," << seen.bottom();
    // Every number in its box at a readable size: the left and right ones never run into the next cell's.
    int rounded = 0;
    for (int row = 0; row < world.rows; ++row)
        for (int col = 0; col < world.cols; ++col)
            for (int action = 0; action < core::kActionCount; ++action) {
                const QRectF cell = grid->cellRect(row, col);
                QFont font = grid->font();
                font.setPixelSize(slotFontPixels(cell.width()));
                ASSERT_GE(font.pixelSize(), 9);
                const QRectF box = slotLabelRect(cell, action);
                const double value = world.reward(row, col, action);
                const QString label = slotLabel(value, font, box);
                EXPECT_LE(QFontMetricsF(font).horizontalAdvance(label), box.width())
                    << label.toStdString() << " at " << row << "," << col;
                // The shown number is the reward to the digits shown.
                EXPECT_NEAR(label.toDouble(), value, std::fabs(value) >= 10 ? 0.5 : std::fabs(value) * 0.05 + 0.005);
                rounded += label != QString::number(value, 'g', 3);
            }
    EXPECT_GT(rounded, 0) << "the carpet's rewards such as -21.9 were expected to be rounded in this cell size";
}

TEST(SlotLabel, ALongNumberInASmallTriangleIsRoundedAndAHugeOneStaysShort) {
    QFont font;
    font.setPixelSize(9);
    const QRectF narrow(0, 0, 20, 10), wide(0, 0, 200, 20);
    EXPECT_EQ(slotLabel(-21.93, font, wide), QStringLiteral("-21.9"));  // as typed where it fits
    EXPECT_EQ(slotLabel(-21.93, font, narrow), QStringLiteral("-22"));
    EXPECT_EQ(slotLabel(1.35, font, narrow), QStringLiteral("1.4"));
    EXPECT_EQ(slotLabel(-1, font, narrow), QStringLiteral("-1"));
    // Not "1000000", and not "1e+06" either: cut to its box, "1.23e+08" read ".2e+0", a small number.
    EXPECT_EQ(slotLabel(1e6, font, narrow), QStringLiteral("1M"));
    EXPECT_EQ(slotLabel(123456789.123, font, wide), QStringLiteral("123M"));
    EXPECT_EQ(slotLabel(-98765432.1, font, wide), QStringLiteral("-98.8M"));
    EXPECT_EQ(slotLabel(-98765432.1, font, QRectF(0, 0, 24, 10)), QStringLiteral("-99M"));
    EXPECT_EQ(slotLabel(2500, font, wide), QStringLiteral("2500"));
    EXPECT_EQ(slotLabel(2.4e15, font, wide), QStringLiteral("2.4e15"));
    EXPECT_EQ(slotLabel(-0.0001, font, narrow), QStringLiteral("-0.0001"));
}

TEST_F(GuiTest, TheInPlaceRewardFieldIsLargeEnoughToTypeAReadableNumber) {
    // An editable world (the classroom default's flat table) at the projector's size, the field over a triangle.
    window->resize(kProjectorWindow);
    processFor(200);
    WorldGridEditor* grid = window->worldEditor()->grid();
    const QPoint slot = grid->slotCentre(2, 1, core::Left).toPoint();
    QTest::mouseDClick(grid, Qt::LeftButton, {}, slot);
    QLineEdit* field = grid->inPlaceEditor();
    ASSERT_TRUE(field->isVisible());
    const QFontMetrics metrics(field->font());
    EXPECT_GE(field->font().pixelSize(), 14) << "the number typed is read from the back of the room";
    EXPECT_GE(field->width(), metrics.horizontalAdvance(QStringLiteral("-12.75")) + 12);
    EXPECT_GE(field->height(), metrics.height() + 6);
    EXPECT_TRUE(grid->rect().contains(field->geometry())) << "the field leaves the grid";
    field->selectAll();
    QTest::keyClicks(field, QStringLiteral("-12.75"));
    EXPECT_EQ(field->text(), QStringLiteral("-12.75"));
    QTest::keyClick(field, Qt::Key_Return);
    EXPECT_FALSE(field->isVisible());
    EXPECT_DOUBLE_EQ(window->worldDocument()->world().reward(2, 1, core::Left), -12.75);
}

}  // namespace
}  // namespace crawlerlab::gui::testing

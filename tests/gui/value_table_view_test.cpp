// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The value table on hand-made snapshots: what it claims without a model,
// and the cycle it computes with one.
#include "app/gui/run/value_table_view.h"

#include <QDockWidget>
#include <QImage>
#include <QPainter>

#include "app/gui/painting/value_table_painting.h"
#include "app/gui/run/setup_panel.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
RunSnapshot uniformSnapshot(int states, core::ActionMask policy, core::StateId state) {
    RunSnapshot snapshot;
    snapshot.agent.values.assign(states, 1.0f);
    snapshot.agent.policy.assign(states, policy);
    snapshot.state = state;
    return snapshot;
}
}  // namespace

TEST(ValueTableView, WithoutAModelItClaimsNoCycle) {
    ValueTableView view;
    view.resize(640, 560);
    view.showSnapshot(uniformSnapshot(25, core::actionBit(core::Right), 0), nullptr, 5, 5);
    EXPECT_FALSE(view.hasCycle());
    EXPECT_TRUE(view.caption().contains("No model"));
    EXPECT_FALSE(view.grab().isNull());
}

TEST(ValueTableView, FindsTheCycleOfAPolicyWithTheModel) {
    QString error;
    const std::optional<World> flat = loadWorld("preset:flat", &error);
    ASSERT_TRUE(flat) << error.toStdString();
    // Everywhere down, except right in the bottom row: a path that ends at the bottom-right corner,
    // where down is blocked; a policy without an available action ends the path.
    RunSnapshot snapshot = uniformSnapshot(25, core::actionBit(core::Down), 0);
    for (int col = 0; col < 5; ++col) snapshot.agent.policy[20 + col] = core::actionBit(core::Right);
    snapshot.agent.policy[24] = core::actionBit(core::Up);
    snapshot.agent.policy[19] = core::actionBit(core::Down);
    ValueTableView view;
    view.resize(640, 560);
    view.showSnapshot(snapshot, &*flat, 5, 5);
    ASSERT_TRUE(view.hasCycle());
    EXPECT_EQ(view.cycle().cycle.length, 2);  // (3,4) down to (4,4), up again
    EXPECT_TRUE(view.caption().contains("2 steps"));
}

// A 400 x 400 world in a 300-pixel view: every cell is in sight (the table used to keep cells of 4 pixels at least
// and ran off the view) and shows its value's colour, the best as red as the map's top, the current state an amber
// square that stays in sight.
TEST(ValueTableView, AWorldWithMoreCellsThanPixelsFitsAndShowsEveryCellsColour) {
    const int side = 400;
    const World world = World::blank(side, side);
    RunSnapshot snapshot = uniformSnapshot(side * side, core::actionBit(core::Right), 0);
    snapshot.agent.values.assign(side * side, 0.0f);
    for (int row = side - 20; row < side; ++row)  // the best: a block of 20 x 20 cells at the bottom right
        for (int col = side - 20; col < side; ++col) snapshot.agent.values[row * side + col] = 5.0f;
    ValueTableView view;
    view.resize(300, 420);
    view.showSnapshot(snapshot, &world, side, side);
    const QRectF first = view.cellRect(0, 0), last = view.cellRect(side - 1, side - 1);
    EXPECT_TRUE(QRectF(view.rect()).contains(first.topLeft()));
    EXPECT_TRUE(QRectF(view.rect()).contains(last.bottomRight())) << "the last cell ends in sight";
    const QImage image = view.grab().toImage();
    const DivergingColourMap map(5.0);
    const auto colourAt = [&](const QRectF& cell) { return image.pixelColor(cell.center().toPoint()); };
    const QColor bestColour = colourAt(view.cellRect(side - 10, side - 10));
    EXPECT_LE(
        std::abs(bestColour.red() - map.colourOf(5.0).red()) + std::abs(bestColour.blue() - map.colourOf(5.0).blue()),
        6)
        << "the best cell has its value's colour";
    EXPECT_EQ(colourAt(view.cellRect(0, 0)), currentStateColour()) << "the current state is amber";
    EXPECT_EQ(colourAt(view.cellRect(200, 200)), map.colourOf(0.0));
}

TEST(ValueTableView, TheQViewNeedsQ) {
    ValueTableView view;
    view.showSnapshot(uniformSnapshot(4, 0, 0), nullptr, 2, 2);
    EXPECT_FALSE(view.hasQ());
    RunSnapshot withQ = uniformSnapshot(4, 0, 0);
    withQ.agent.q.assign(16, 0.5f);
    // A Q worked out from V (value iteration's) is no learned Q: the view does not offer it.
    view.showSnapshot(withQ, nullptr, 2, 2);
    EXPECT_FALSE(view.hasQ());
    withQ.agent.learnsQ = true;
    view.showSnapshot(withQ, nullptr, 2, 2);
    EXPECT_TRUE(view.hasQ());
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

// The Q view in a projector's 1024x768 window with the learning curves open (Ctrl+L, then Q): the numbers of two
// neighbouring cells' facing wedges stay apart, a clear strip on either side of the line between the cells
// ("24.31 | 24.60", never "24.3124.60"). Ink is a pixel far from its wedge's colour.
TEST_F(GuiTest, QNumbersOfNeighbouringCellsStayApartInASmallTable) {
    window->resize(1024, 768);
    choose(window->setupPanel()->algorithmBox(), QStringLiteral("qlearning"));
    runner().run(20000);
    settle();
    QTest::keyClick(window.get(), Qt::Key_L, Qt::ControlModifier);
    QTest::keyClick(window.get(), Qt::Key_Q);
    ASSERT_TRUE(processUntil([&] { return window->curvesDock()->isVisible() && window->valueTable()->showQ(); }, 5000));
    window->refreshNow();
    processFor(100);
    ValueTableView& view = *window->valueTable();
    const QImage image = view.grab().toImage();
    const int current = runner().snapshot().state;
    const auto distance = [](QColor a, QColor b) {
        return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
    };
    int pairs = 0;
    for (int row = 0; row < session->rows(); ++row)
        for (int col = 0; col + 1 < session->cols(); ++col) {
            if (row * session->cols() + col == current || row * session->cols() + col + 1 == current) continue;
            const QRectF left = view.cellRect(row, col), right = view.cellRect(row, col + 1);
            const int border = qRound(left.right());
            const double size = qMin(left.width(), left.height());
            // Each wedge's colour, away from its number; then the band of the numbers beside the border.
            const QColor leftFill = image.pixelColor(qRound(left.center().x() + 0.38 * left.width()),
                                                     qRound(left.center().y() + 0.22 * left.height()));
            const QColor rightFill = image.pixelColor(qRound(right.center().x() - 0.38 * right.width()),
                                                      qRound(right.center().y() + 0.22 * right.height()));
            // An untried wedge is hatched (its colour sampled could be a hatch line), and its "–" is short: not a
            // pair whose numbers could meet.
            const std::vector<core::ActionMask>& visited = runner().snapshot().agent.visited;
            const int s = row * session->cols() + col;
            if (visited.size() == static_cast<size_t>(session->rows() * session->cols()) &&
                (!core::hasAction(visited[s], core::Right) || !core::hasAction(visited[s + 1], core::Left)))
                continue;
            for (int y = qRound(left.center().y() - 0.08 * size); y <= qRound(left.center().y() + 0.08 * size); ++y) {
                SCOPED_TRACE(::testing::Message() << "cells (" << row << "," << col << ") and (" << row << ","
                                                  << col + 1 << "), y " << y << ", cell " << size << " px");
                EXPECT_LT(distance(image.pixelColor(border - 3, y), leftFill), 120);
                EXPECT_LT(distance(image.pixelColor(border + 3, y), rightFill), 120);
            }
            ++pairs;
        }
    EXPECT_GE(pairs, 10);
    EXPECT_LT(view.shownCellSize(), 90) << "the table is a small one at 1024x768";
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

// A V cell as the cliff and windy presets show it at 1024x768 (25-35 px) and larger: its number stays inside the
// cell with a clear pixel on either side and whole in height, so that two neighbours never run together ("-9.73-9.19"),
// and away from the corner marks (the start's S, the cycle's ⊙), which would cover its first or last digit. Ink is a
// pixel far from the cell's colour; the marks' places are the painter's own geometry.
TEST(ValueCellPainting, TheNumberFitsItsCellAndLeavesTheCornerMarksFree) {
    const DivergingColourMap map(50.0);
    for (const int size : {21, 26, 32, 40, 53, 80}) {
        for (const double value : {-9.73, 49.5, -12.34, 10.7, 0.22, -1234567.0}) {
            SCOPED_TRACE(::testing::Message() << "cell " << size << " px, V " << value);
            QImage image(size + 20, size + 20, QImage::Format_RGB32);
            image.fill(Qt::white);
            const QRectF cell(10, 10, size, size);
            CellContent content;
            content.hasValue = true;
            content.value = value;
            {
                QPainter painter(&image);
                paintValueCell(painter, cell, content, map);
            }
            const QColor background = map.colourOf(value);
            const double radius = size * 0.085;
            const QPointF ring = cycleMarkCentre(cell);
            const QRectF cycleMark(ring - QPointF(radius, radius), QSizeF(2 * radius, 2 * radius));
            const QRectF startBadge(cell.left() + size * 0.03, cell.top() + size * 0.03, size * 0.17, size * 0.17);
            int ink = 0;
            int left = image.width(), right = -1, top = image.height(), bottom = -1;
            QStringList covered;
            for (int y = qRound(cell.top()) + 2; y < qRound(cell.bottom()) - 1; ++y)
                for (int x = qRound(cell.left()) + 1; x < qRound(cell.right()); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    const int distance = std::abs(c.red() - background.red()) +
                                         std::abs(c.green() - background.green()) +
                                         std::abs(c.blue() - background.blue());
                    if (distance < 150) continue;
                    ++ink;
                    left = qMin(left, x);
                    right = qMax(right, x);
                    top = qMin(top, y);
                    bottom = qMax(bottom, y);
                    const QPointF p(x + 0.5, y + 0.5);
                    if (cycleMark.contains(p) || startBadge.contains(p))
                        covered << QStringLiteral("(%1,%2)").arg(x).arg(y);
                }
            EXPECT_GT(ink, 5) << "a number is drawn";
            EXPECT_GE(left, cell.left() + 2) << "the number reaches the cell's left edge";
            EXPECT_LE(right, cell.right() - 2) << "the number reaches the cell's right edge";
            // Digits are about 0.7 of the font's pixel size high (8 pixels at the least); a clipped number less.
            // (A value of millions is drawn in a smaller font, by design.)
            if (std::fabs(value) < 100) {
                EXPECT_GE(bottom - top + 1, 0.6 * std::max(8.0, size * 0.21)) << "the number is cut off";
            }
            EXPECT_TRUE(covered.isEmpty()) << "a corner mark would cover " << covered.join(' ').toStdString();
        }
    }
}

// A V of hundreds of millions in a 70-pixel cell (a world of huge rewards): the table's short form in a font
// near its neighbours', not nine digits shrunk to run from edge to edge.
TEST(ValueCellPainting, AHugeValueReadsInTheShortForm) {
    QImage image(100, 100, QImage::Format_RGB32);
    QPainter painter(&image);
    QFont font;
    font.setPixelSize(15);
    font.setBold(true);
    EXPECT_EQ(fitNumber(painter, font, 189932960.0, 63), QStringLiteral("190M"));
    EXPECT_GE(painter.font().pixelSize(), 15 * 3 / 4);
    EXPECT_EQ(fitNumber(painter, font, -98765432.0, 63), QStringLiteral("-98.8M"));
    EXPECT_EQ(fitNumber(painter, font, 12.5, 63), QStringLiteral("12.50"));
    EXPECT_EQ(shortNumber(999960), QStringLiteral("1M"));
    EXPECT_EQ(shortNumber(12345), QStringLiteral("12.3k"));
}

// An export's title too long for the table's width was elided in its middle to "…SARSA · γ 0.95 · ε 0.1 · step
// 10468665", which reads as SARSA for Q-learning: the world's name gives way, the algorithm and the numbers stay.
TEST(ValueTableView, AnExportTitleElidesTheWorldsNameAndKeepsTheAlgorithmAndTheNumbers) {
    QFont font;
    font.setPixelSize(9);
    font.setBold(true);
    const QFontMetricsF metrics(font);
    const QString tail = QStringLiteral(" · Q-learning / SARSA · γ 0.95 · ε 0.1 · step 10468665");
    const QString title = QStringLiteral("Reward-table crawler on the rough surface (my own world)") + tail;
    const double width = metrics.horizontalAdvance(tail) + metrics.horizontalAdvance(QStringLiteral("Reward-t…"));
    const QString shown = ValueTableView::fittedTitle(title, metrics, width);
    EXPECT_TRUE(shown.endsWith(tail)) << shown.toStdString();
    EXPECT_TRUE(shown.startsWith(QStringLiteral("Rew"))) << shown.toStdString();
    EXPECT_TRUE(shown.contains(QStringLiteral("…"))) << shown.toStdString();
    EXPECT_LE(metrics.horizontalAdvance(shown), width);
    // A title that fits is left as it is.
    EXPECT_EQ(ValueTableView::fittedTitle(title, metrics, metrics.horizontalAdvance(title) + 1), title);
}

// The short form across the float range: T up to a thousand T, then a power of ten whose mantissa is rounded
// first (the float nearest 1e15 is 999999986991104, once written "10e14").
TEST(ValueCellPainting, TheShortFormReadsAcrossTheFloatRange) {
    EXPECT_EQ(shortNumber(950e12), QStringLiteral("950T"));
    EXPECT_EQ(shortNumber(double(1e15f)), QStringLiteral("1e15"));
    EXPECT_EQ(shortNumber(999.96e12), QStringLiteral("1e15"));
    EXPECT_EQ(shortNumber(double(1e18f)), QStringLiteral("1e18"));
    EXPECT_EQ(shortNumber(-2.5e20), QStringLiteral("-2.5e20"));
    EXPECT_EQ(shortNumber(double(3.4e38f)), QStringLiteral("3.4e38"));
    EXPECT_EQ(shortNumber(9.96e37, 2), QStringLiteral("1e38"));
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

namespace {
// The dark (arrow) pixels of `image` on the row through `centre`, from 3 to `reach` pixels right of it.
int darkPixelsRightOf(const QImage& image, QPoint centre, int reach) {
    int dark = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = 3; dx <= reach; ++dx) {
            const QColor c = image.pixelColor(centre + QPoint(dx, dy));
            if (c.red() < 60 && c.green() < 60 && c.blue() < 60) ++dark;
        }
    return dark;
}
}  // namespace

// A small cell (the cliff world beside the curves dock) drops detail rather than shrinking it past reading: the
// Q view's numbers give way to its greedy arrows, the arrows and the S/C/T letters keep a readable size.
TEST(ValueTableView, ASmallCellShowsArrowsInsteadOfUnreadableQNumbers) {
    const CellDetail small = cellDetail(44), large = cellDetail(120);
    EXPECT_FALSE(small.qNumbers);
    EXPECT_TRUE(large.qNumbers);
    EXPECT_TRUE(small.valueNumber);
    EXPECT_TRUE(cellDetail(30).valueNumber) << "the cliff at 1024x768 shows its values";
    EXPECT_FALSE(cellDetail(16).valueNumber);
    for (const double size : {24.0, 30.0, 44.0, 60.0}) {
        EXPECT_GE(cellDetail(size).badgeSide, std::min(12.0, size * 0.4)) << size;
        EXPECT_GE(cellDetail(size).badgeFontPixels, 8) << size;
        EXPECT_GE(cellDetail(size).minimumArrowLength, std::min(9.0, size * 0.3)) << size;
    }
    // Painted: dark blue wedges (their numbers would be white), the greedy move right drawn as a dark arrow.
    CellContent content;
    content.hasQ = true;
    content.available = static_cast<core::ActionMask>((1u << core::kActionCount) - 1);
    content.greedy = core::actionBit(core::Right);
    for (double& q : content.q) q = 50;
    const DivergingColourMap map(50.0);
    QImage image(44, 44, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        paintQCell(painter, QRectF(0, 0, 44, 44), content, map);
    }
    EXPECT_GE(darkPixelsRightOf(image, QPoint(22, 22), 10), 8) << "no greedy arrow in the small Q cell";
    // The V view's arrows in a 30-pixel cell (below its number) are arrows, not dots.
    CellContent value;
    value.hasValue = true;
    value.greedy = core::actionBit(core::Right);
    QImage small30(30, 30, QImage::Format_ARGB32);
    small30.fill(Qt::white);
    {
        QPainter painter(&small30);
        painter.setRenderHint(QPainter::Antialiasing);
        paintValueCell(painter, QRectF(0, 0, 30, 30), value, map);
    }
    int dark = 0;  // below the number's box (rows from 0.22 + 8 px * 1.25 of the cell down), right of the hub
    for (int y = 18; y < 29; ++y)
        for (int x = 17; x < 29; ++x) {
            const QColor c = small30.pixelColor(x, y);
            if (c.red() < 60 && c.green() < 60 && c.blue() < 60) ++dark;
        }
    EXPECT_GE(dark, 6) << "the arrow of a 30-pixel cell is a dot";
}

}  // namespace crawlerlab::gui::testing

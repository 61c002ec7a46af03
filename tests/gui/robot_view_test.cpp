// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The robot view on the kinematic crawler: it repaints, its painted tip is
// where the environment's own pose puts it, and a grid world gets a note.
#include "app/gui/robot/robot_view.h"

#include <QChart>
#include <QDockWidget>
#include <QImage>
#include <QLineSeries>
#include <QPainter>
#include <QRegularExpression>
#include <QTest>
#include <cmath>

#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/window/screenshot_writer.h"
#include "gui_test_support.h"
#include "sdk/painting/crawler_painter.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, TheRobotViewFollowsTheKinematicCrawlersPose) {
    ASSERT_TRUE(session->registry().environmentPlugin("crawler"));
    ASSERT_TRUE(window->chooseCrawler("carpet"));
    RobotView& view = *window->robotView();
    ASSERT_TRUE(view.hasAnimation());
    ScreenshotWriter driver(*window);
    for (int i = 0; i < 6; ++i) {
        const long long paints = view.paintCount();
        driver.runSteps(1);
        // Let the replayed move finish on screen (its end pose painted), however late a loaded machine paints.
        processFor(RobotView::moveDurationMs() + 60);
        ASSERT_TRUE(processUntil([&] { return !view.isMoving(); }, 10000)) << "the move never ended on screen";
        EXPECT_GT(view.paintCount(), paints);
        const RunSnapshot snapshot = runner().snapshot();
        // The environment's pose of the current state, with the body where the counted reward puts it.
        const EnvironmentAnimation* animation = session->animation();
        const CrawlerScene unit = animation->scene(snapshot.state, -1, 1.0, 0);
        const double bodyX = snapshot.cumulative / (unit.counts / unit.distance);
        const CrawlerScene expected = animation->scene(snapshot.state, -1, bodyX, 0);
        const QPointF tip =
            CrawlerPainter::worldToView(expected, view.rect()).map(QPointF(expected.pose.tip.x, expected.pose.tip.z));
        EXPECT_LT(std::hypot(view.paintedTip().x() - tip.x(), view.paintedTip().y() - tip.y()), 1.0)
            << "step " << snapshot.steps;
    }
}

TEST_F(GuiTest, TheRobotViewMovesTheTipDuringAStep) {
    ASSERT_TRUE(window->chooseCrawler("carpet"));
    RobotView& view = *window->robotView();
    ScreenshotWriter driver(*window);
    QPointF start;
    bool moved = false;
    for (int i = 0; i < 4 && !moved; ++i) {
        processFor(RobotView::moveDurationMs() + 60);
        start = view.paintedTip();
        driver.runSteps(1);
        processFor(RobotView::moveDurationMs() / 3);
        view.repaint();
        const QPointF middle = view.paintedTip();
        moved = std::hypot(middle.x() - start.x(), middle.y() - start.y()) > 0.5;
    }
    EXPECT_TRUE(moved);
}

TEST_F(GuiTest, TheRobotDocksDistanceIsTheDistanceChartsInCounts) {
    // The classroom default (the reward-table crawler on flat), where the drawn body moves 12 ruler units a count.
    window->curvesDock()->show();
    runner().run(2000);
    settle();
    processFor(RobotView::moveDurationMs() + 60);
    LearningCurvesPanel& curves = *window->curves();
    QChart* distance = curves.chart(LearningCurvesPanel::Cumulative);
    EXPECT_EQ(distance->title(), QStringLiteral("Distance (counts)"));
    auto* series = qobject_cast<QLineSeries*>(distance->series().front());
    ASSERT_TRUE(series && series->count() > 0);
    const double charted = series->at(series->count() - 1).y();
    ASSERT_GT(charted, 100);
    const QStringList lines = CrawlerPainter::counterText(window->robotView()->currentScene()).split('\n');
    ASSERT_EQ(lines.size(), 2);
    // "distance 658 counts": the chart's last value, with its unit.
    const QRegularExpression counts(QStringLiteral("^distance ([0-9,]+) counts$"));
    const QRegularExpressionMatch match = counts.match(lines[0]);
    ASSERT_TRUE(match.hasMatch()) << lines[0].toStdString();
    EXPECT_NEAR(match.captured(1).remove(',').toDouble(), charted, 0.5);
    EXPECT_NEAR(match.captured(1).remove(',').toDouble(), runner().snapshot().cumulative, 0.5);
    // The body's place is in the ruler's units, which are not counts, and says so.
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral("body at x = "))) << lines[1].toStdString();
    // A grid world's cumulative reward is no distance.
    ASSERT_TRUE(window->openWorld(QStringLiteral("preset:cliff")));
    EXPECT_EQ(distance->title(), QStringLiteral("Cumulative reward"));
}

// A run of huge rewards puts the body at x = 2.4e15, where a float pose has lost the body's shape: the robot is
// drawn as at the start of the ruler, its counter still says how far it went.
TEST_F(GuiTest, ABodyFarOutIsDrawnWholeAndItsCounterStillSaysWhereItIs) {
    const EnvironmentAnimation* animation = session->animation();
    ASSERT_TRUE(animation);
    RunSnapshot snapshot = runner().snapshot();
    snapshot.steps = 1;
    const auto tipAt = [&](double cumulative, QString* counter) {
        RobotView view;
        view.resize(400, 240);
        snapshot.cumulative = cumulative;
        view.showSnapshot(animation, snapshot, session->cols());
        view.grab();
        if (counter) *counter = CrawlerPainter::counterText(view.currentScene()).section('\n', 0, 0);
        return view.paintedTip();
    };
    const QPointF home = tipAt(0, nullptr);
    QString counter;
    const QPointF far = tipAt(2e14, &counter);
    EXPECT_LT(std::hypot(far.x() - home.x(), far.y() - home.y()), 1.0)
        << "the tip is drawn at " << far.x() << "," << far.y() << " rather than " << home.x() << "," << home.y();
    EXPECT_EQ(counter, QStringLiteral("distance 200,000,000,000,000 counts"));
}

// A tall dock (the editor closed) must not blow the ruler's numbers up, and a far body's long labels are
// grouped, whole and apart rather than cut or run into each other.
TEST_F(GuiTest, TheRulerLabelsStayReadableInATallDockAndFarOut) {
    const EnvironmentAnimation* animation = session->animation();
    ASSERT_TRUE(animation);
    RunSnapshot snapshot = runner().snapshot();
    snapshot.steps = 1;
    for (const double cumulative : {0.0, 9.2e6}) {
        RobotView view;
        view.resize(360, 700);
        snapshot.cumulative = cumulative;
        view.showSnapshot(animation, snapshot, session->cols());
        view.grab();
        const QRectF target = view.rect();
        EXPECT_LE(CrawlerPainter::rulerFontPixels(target), 13);
        QFont font = view.font();
        font.setPixelSize(CrawlerPainter::rulerFontPixels(target));
        const CrawlerScene scene = view.currentScene();
        const double offset = CrawlerPainter::rulerOffsetFor(scene.pose.bodyX, scene.extent);
        CrawlerScene posed = scene;
        posed.pose = animation->scene(snapshot.state, -1, scene.pose.bodyX - offset, 0).pose;
        const QList<CrawlerPainter::RulerLabel> labels = CrawlerPainter::rulerLabels(posed, target, offset, font);
        ASSERT_GE(labels.size(), 2) << "at " << cumulative;
        for (int i = 0; i < labels.size(); ++i) {
            EXPECT_TRUE(target.contains(labels[i].box)) << labels[i].text.toStdString();
            if (i > 0) {
                EXPECT_LT(labels[i - 1].box.right(), labels[i].box.left()) << labels[i].text.toStdString();
            }
            if (cumulative > 0) {
                EXPECT_TRUE(labels[i].text.contains(',')) << labels[i].text.toStdString();
            }
        }
    }
}

// Rewards of 1e18 move the body 1e18 units in one step; the animation passes through x where adding a tick's
// spacing changes nothing. The ruler must still end (it stepped for ever: the window froze).
TEST_F(GuiTest, TheRulerEndsWhereTheTickSpacingIsBelowTheNumbersPrecision) {
    const EnvironmentAnimation* animation = session->animation();
    ASSERT_TRUE(animation);
    CrawlerScene scene = animation->scene(0, -1, 1e18, 0);
    ASSERT_EQ(scene.pose.bodyX + 0.1, scene.pose.bodyX) << "the test needs a body past the spacing's precision";
    const QRectF target(0, 0, 400, 240);
    const QList<CrawlerPainter::RulerLabel> labels = CrawlerPainter::rulerLabels(scene, target, 0, QFont());
    EXPECT_LE(labels.size(), 1);
    QImage image(400, 240, QImage::Format_ARGB32);
    QPainter painter(&image);
    CrawlerPainter::paint(painter, scene, target, QStringLiteral("far"), 0);
}

TEST_F(GuiTest, AGridWorldHasNoRobot) {
    // The demo's reward-table crawler is drawn; a grid world that is no crawler has nothing to draw.
    EXPECT_TRUE(window->robotView()->hasAnimation());
    ASSERT_TRUE(window->openWorld("preset:cliff"));
    ASSERT_EQ(session->choice().environmentId, "gridworld");
    EXPECT_FALSE(window->robotView()->hasAnimation());
    EXPECT_FALSE(window->robotView()->grab().isNull());
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The learning-curves dock takes the runner's metric rows while it runs, downsampled to a bounded
// number of points, and starts over with a new run.
#include <QChartView>
#include <QDockWidget>
#include <QLineSeries>

#include "app/gui/run/curve_buffer.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/run_commands.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

TEST(CurveBuffer, KeepsAtMostItsPointsAndTheirAverages) {
    CurveBuffer buffer(100);
    for (int i = 1; i <= 100000; ++i) buffer.add(i, i % 2 == 0 ? 1.0 : 0.0);
    const QList<QPointF> points = buffer.points();
    EXPECT_LE(points.size(), 101);
    EXPECT_GE(points.size(), 50);
    EXPECT_EQ(buffer.samples(), 100000);
    // Buckets of an even number of alternating 0s and 1s average to one half.
    for (qsizetype i = 0; i + 1 < points.size(); ++i) EXPECT_DOUBLE_EQ(points[i].y(), 0.5);
    for (qsizetype i = 1; i < points.size(); ++i) EXPECT_GT(points[i].x(), points[i - 1].x());
    buffer.clear();
    EXPECT_TRUE(buffer.points().isEmpty());
}

TEST_F(GuiTest, CurvesDockReceivesPointsWhileRunning) {
    window->curvesDock()->show();
    LearningCurvesPanel& curves = *window->curves();
    EXPECT_EQ(curves.stepsSeen(), 0);
    window->runCommands()->runFullSpeed();
    // The window's own frame timer feeds the dock while the run goes on.
    ASSERT_TRUE(processUntil([&] { return curves.pointCount(LearningCurvesPanel::Reward) > 10; }, 10000));
    EXPECT_TRUE(runner().isRunning());
    processUntil([&] { return runner().snapshot().steps > 50000; }, 10000);
    window->runCommands()->pause();
    settle();
    window->refreshNow();
    const long long steps = runner().snapshot().steps;
    EXPECT_EQ(curves.stepsSeen(), steps);
    for (auto chart : {LearningCurvesPanel::Reward, LearningCurvesPanel::Cumulative, LearningCurvesPanel::Residual,
                       LearningCurvesPanel::Epsilon}) {
        EXPECT_GT(curves.pointCount(chart), 0) << LearningCurvesPanel::chartKey(chart).toStdString();
        EXPECT_LE(curves.pointCount(chart), LearningCurvesPanel::kMaxPoints + 1);
    }
    // The cumulative curve ends near the runner's own total.
    auto* cumulative = qobject_cast<QLineSeries*>(curves.chart(LearningCurvesPanel::Cumulative)->series().front());
    ASSERT_TRUE(cumulative);
    EXPECT_NEAR(cumulative->at(cumulative->count() - 1).x(), static_cast<double>(steps), steps * 0.01 + 1);

    // Reset: a new run, new curves.
    window->resetRun();
    settle();
    EXPECT_EQ(curves.stepsSeen(), 0);
    EXPECT_EQ(curves.pointCount(LearningCurvesPanel::Reward), 0);
}

TEST_F(GuiTest, CurvesGatherWhileTheDockIsHiddenAndShowEpisodes) {
    ASSERT_FALSE(window->curvesDock()->isVisible());
    // The cliff world is episodic: episodes end at the goal and in the cliff.
    ASSERT_TRUE(window->openWorld(QStringLiteral("preset:cliff")));
    ASSERT_TRUE(window->chooseAlgorithm(QStringLiteral("qlearning")));
    runner().run(3000);
    settle();
    window->refreshNow();
    LearningCurvesPanel& curves = *window->curves();
    EXPECT_EQ(curves.stepsSeen(), 3000);
    window->curvesDock()->show();
    QApplication::processEvents();
    ASSERT_GT(runner().snapshot().episodes, 0);
    EXPECT_EQ(curves.episodesSeen(), runner().snapshot().episodes);
    EXPECT_GT(curves.pointCount(LearningCurvesPanel::Episodes), 0);
    EXPECT_GT(curves.pointCount(LearningCurvesPanel::Reward), 0);
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The learning-curves dock draws the runner's curves of the whole run while it runs, in a bounded number of
// points, from step 1 however long the run, with nice axis labels; and starts over with a new run.
#include <QCategoryAxis>
#include <QChartView>
#include <QDockWidget>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/session/session_files.h"
#include "app/gui/window/screenshot_writer.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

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
        EXPECT_LE(curves.pointCount(chart), 2 * 513);
    }
    // The cumulative curve ends near the runner's own total.
    auto* cumulative = qobject_cast<QLineSeries*>(curves.chart(LearningCurvesPanel::Cumulative)->series().front());
    ASSERT_TRUE(cumulative);
    EXPECT_NEAR(cumulative->at(cumulative->count() - 1).x(), static_cast<double>(steps), steps * 0.01 + 1);

    // Reset: a new run, new curves (a run this long at full speed is asked about first).
    if (steps >= MainWindow::kAskBeforeResetSteps)
        whenDialogOpens([](QWidget* dialog) { click(*dialog, QStringLiteral("Start over")); });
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

TEST_F(GuiTest, AFullSpeedRunIsShownFromStepOneWithinHalfASecondAndWithReadableAxes) {
    window->curvesDock()->show();
    QApplication::processEvents();
    LearningCurvesPanel& curves = *window->curves();
    QElapsedTimer clock;
    clock.start();
    window->runCommands()->runFullSpeed();
    ASSERT_TRUE(processUntil([&] { return curves.pointCount(LearningCurvesPanel::Reward) > 0; }, 5000));
    EXPECT_LT(clock.elapsed(), 500) << "the first curve points came after " << clock.elapsed() << " ms";
    // Far more steps than the metric log keeps rows of (100000): the curves must still begin at step 1.
    ASSERT_TRUE(processUntil([&] { return runner().snapshot().steps > 1500000; }, 60000));
    window->runCommands()->pause();
    settle();
    const long long steps = runner().snapshot().steps;
    EXPECT_EQ(curves.stepsSeen(), steps);
    auto* reward = qobject_cast<QLineSeries*>(curves.chart(LearningCurvesPanel::Reward)->series().front());
    auto* cumulative = qobject_cast<QLineSeries*>(curves.chart(LearningCurvesPanel::Cumulative)->series().front());
    ASSERT_TRUE(reward && cumulative);
    const double bucket = static_cast<double>(steps) / 200;  // at least 256 buckets cover the run
    EXPECT_LE(reward->at(0).x(), bucket);
    EXPECT_LE(cumulative->at(0).x(), bucket);
    EXPECT_GE(cumulative->at(cumulative->count() - 1).x(), steps - bucket);
    // The rise is there: the moving average starts at 0 and reaches the optimal gait's 0.4.
    double low = 1, high = 0;
    for (const QPointF& p : reward->points()) low = std::min(low, p.y()), high = std::max(high, p.y());
    EXPECT_LE(low, 0.05);
    // The envelope of a 50-step average: exploration's lucky moves lift a window a little above the gait's 0.4.
    EXPECT_GE(high, 0.37);
    EXPECT_LE(high, 0.5);
    // Every axis label is a nice number with k or M: "0", "500k", "1.5M", "0.35", never "1270145.0".
    const QRegularExpression nice(QStringLiteral("^-?\\d{1,3}(\\.\\d{1,2})?[kM]?$"));
    for (auto chart : {LearningCurvesPanel::Reward, LearningCurvesPanel::Cumulative, LearningCurvesPanel::Epsilon}) {
        for (QAbstractAxis* axis : curves.chart(chart)->axes()) {
            auto* category = qobject_cast<QCategoryAxis*>(axis);
            ASSERT_TRUE(category) << LearningCurvesPanel::chartKey(chart).toStdString();
            EXPECT_GE(category->categoriesLabels().size(), 2);
            for (const QString& label : category->categoriesLabels())
                EXPECT_TRUE(nice.match(label).hasMatch()) << label.toStdString();
        }
    }
}

namespace {
/** The tick labels of `chart`'s axis along `orientation` (the first one), as the chart shows them. */
QStringList tickLabels(QChart* chart, Qt::Orientation orientation) {
    auto* axis = qobject_cast<QCategoryAxis*>(chart->axes(orientation).value(0));
    return axis ? axis->categoriesLabels() : QStringList();
}
/** A tick label's number: "10k" is 10000, "2.5M" 2500000. */
double tickValue(QString label) {
    double unit = 1;
    if (label.endsWith(QLatin1Char('k'))) unit = 1e3;
    if (label.endsWith(QLatin1Char('M'))) unit = 1e6;
    if (unit != 1) label.chop(1);
    return label.toDouble() * unit;
}
}  // namespace

TEST_F(GuiTest, AfterAStartOverTheAxesFitTheNewRunAndStepsAreWholeNumbers) {
    window->curvesDock()->show();
    LearningCurvesPanel& curves = *window->curves();
    QChart* distance = curves.chart(LearningCurvesPanel::Cumulative);
    runner().run(20000);
    settle();
    // The flat crawler walks about 0.3 a step: a distance in the thousands.
    ASSERT_GT(tickValue(tickLabels(distance, Qt::Vertical).last()), 1000)
        << tickLabels(distance, Qt::Vertical).join(' ').toStdString();
    // Start over (Reset) and one step (N): the distance axis is that of one step, the step axis counts whole steps.
    window->resetRun();
    settle();
    processFor(300);
    const auto* y = qobject_cast<QCategoryAxis*>(distance->axes(Qt::Vertical).value(0));
    ASSERT_TRUE(y);
    EXPECT_LE(y->max(), 1) << "at step 0, the old run's range: "
                           << tickLabels(distance, Qt::Vertical).join(' ').toStdString();
    EXPECT_GE(tickLabels(distance, Qt::Vertical).size(), 2);
    QTest::keyClick(window.get(), Qt::Key_N);
    settle();
    processFor(300);
    ASSERT_EQ(curves.stepsSeen(), 1);
    EXPECT_LE(y->max(), 10) << "the old run's range: " << tickLabels(distance, Qt::Vertical).join(' ').toStdString();
    EXPECT_GE(tickLabels(distance, Qt::Vertical).size(), 2);
    for (auto chart : {LearningCurvesPanel::Reward, LearningCurvesPanel::Cumulative, LearningCurvesPanel::Epsilon})
        for (const QString& label : tickLabels(curves.chart(chart), Qt::Horizontal))
            EXPECT_FALSE(label.contains(QLatin1Char('.'))) << "a fractional step: " << label.toStdString();
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

namespace {
/** The labels `axis` shows: a category axis's ticks, a log axis's powers of its base within its range. */
QStringList shownLabels(QAbstractAxis* axis) {
    if (auto* category = qobject_cast<QCategoryAxis*>(axis)) return category->categoriesLabels();
    QStringList labels;
    if (auto* log = qobject_cast<QLogValueAxis*>(axis)) {
        const double step = std::log(log->base());
        for (double e = std::ceil(std::log(log->min()) / step - 1e-9); e <= std::log(log->max()) / step + 1e-9; ++e)
            labels << QString::asprintf("%.0e", std::pow(log->base(), e));
    }
    return labels;
}
}  // namespace

// The cliff with Q-learning in a projector's 1024x768 window with the learning curves open: episodes by the
// million, a residual over eight decades. Qt Charts gives each label its share of the plot (its height on a
// vertical axis, its width on a horizontal one) and shows a label that does not fit as "…"; every label of
// every chart must fit its share.
TEST_F(GuiTest, AtAProjectorsSizeEveryChartLabelFitsItsShareOfThePlot) {
    window->resize(1024 - 8, 768 - 40);
    ASSERT_TRUE(window->startDefault(QStringLiteral("preset:cliff"), QStringLiteral("qlearning")));
    window->curvesDock()->show();
    runner().run(300000);
    settle();
    window->refreshNow();
    processFor(300);
    LearningCurvesPanel& curves = *window->curves();
    ASSERT_GT(curves.episodesSeen(), 1000);
    for (int c = 0; c < LearningCurvesPanel::ChartCount; ++c) {
        QChart* chart = curves.chart(static_cast<LearningCurvesPanel::Chart>(c));
        const QRectF plot = chart->plotArea();
        for (QAbstractAxis* axis : chart->axes()) {
            const QStringList labels = shownLabels(axis);
            const QFontMetricsF metrics(axis->labelsFont());
            SCOPED_TRACE(::testing::Message()
                         << LearningCurvesPanel::chartKey(static_cast<LearningCurvesPanel::Chart>(c)).toStdString()
                         << " " << (axis->orientation() == Qt::Vertical ? "y" : "x") << " axis: "
                         << labels.join(' ').toStdString() << " in a plot of " << plot.width() << "x" << plot.height());
            EXPECT_GE(labels.size(), 2);
            if (axis->orientation() == Qt::Vertical) {
                EXPECT_LE(labels.size() * metrics.height(), plot.height());
            } else {
                double widest = 0;
                for (const QString& label : labels) widest = std::max(widest, metrics.horizontalAdvance(label));
                EXPECT_LE(labels.size() * widest, plot.width());
            }
        }
    }
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

// A reopened session goes on at its own step: its curves start there, at the step numbers the counter shows,
// rather than at 0 as if the session's steps had not happened.
TEST_F(GuiTest, AReopenedSessionsCurvesCarryItsOwnStepNumbers) {
    window->curvesDock()->show();
    ScreenshotWriter(*window).runSteps(2000);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("curves.session.json"));
    ASSERT_TRUE(window->sessionFiles()->saveTo(path));
    ASSERT_TRUE(window->openSession(path));
    for (int i = 0; i < 5; ++i) QTest::keyClick(window.get(), Qt::Key_N);
    ScreenshotWriter(*window).runSteps(1000);
    window->refreshNow();
    settle();
    LearningCurvesPanel& curves = *window->curves();
    for (auto chart : {LearningCurvesPanel::Reward, LearningCurvesPanel::Cumulative, LearningCurvesPanel::Epsilon}) {
        SCOPED_TRACE(LearningCurvesPanel::chartKey(chart).toStdString());
        auto* line = qobject_cast<QLineSeries*>(curves.chart(chart)->series().value(0));
        ASSERT_TRUE(line && line->count() > 1);
        EXPECT_GT(line->at(0).x(), 2000) << "the curve starts before the session's step";
        // The envelope's last bucket ends the curve at the last step, to a bucket's width.
        EXPECT_GT(line->at(line->count() - 1).x(), 2950);
        EXPECT_LE(line->at(line->count() - 1).x(), 3005);
        auto* x = qobject_cast<QCategoryAxis*>(curves.chart(chart)->axes(Qt::Horizontal).value(0));
        ASSERT_TRUE(x);
        EXPECT_GT(x->min(), 0) << "the axis starts at 0: "
                               << tickLabels(curves.chart(chart), Qt::Horizontal).join(' ').toStdString();
        EXPECT_LE(x->min(), 2001);
        EXPECT_GE(x->max(), 3005);
    }
}

}  // namespace crawlerlab::gui::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The responsiveness figures: at full speed on the 5x5 crawler the window repaints
// at 30 frames/s or more, and learning runs at 50 % or more of the speed of
// the same setup on a headless Runner, measured here in the same process.
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "app/gui/run/run_commands.h"
#include "app/gui/run/value_table_view.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
const int kMeasureMs = 2000;

struct Rate {
    double stepsPerSecond = 0;
    double framesPerSecond = 0;
};

// The window's own setup (LearningSession::start), without a window.
double headlessStepsPerSecond(LearningSession& session) {
    QString error;
    const SessionChoice& choice = session.choice();
    auto environment =
        session.registry().environmentPlugin(choice.environmentId)->create(choice.environmentParameters, &error);
    auto agent = session.registry().agentPlugin(choice.agentId)->create(choice.agentParameters, &error);
    EXPECT_TRUE(environment && agent) << error.toStdString();
    if (!environment || !agent) return 0;
    environment->seed(choice.seed);
    agent->seed(choice.seed);
    Runner runner;
    RunnerOptions options;
    options.publishIntervalMs = 25;
    EXPECT_TRUE(runner.setup(std::move(environment), std::move(agent), options, &error));
    QElapsedTimer clock;
    clock.start();
    runner.runContinuously(0);
    QThread::msleep(kMeasureMs);
    runner.pause();
    runner.waitForIdle();
    const double seconds = clock.nsecsElapsed() / 1e9;
    return runner.snapshot().steps / seconds;
}

Rate windowRate(MainWindow& window) {
    const long long paintsBefore = window.valueTable()->paintCount();
    QElapsedTimer clock;
    clock.start();
    window.runCommands()->runFullSpeed();
    // The window's real event loop, as when a person watches it.
    QEventLoop loop;
    QTimer::singleShot(kMeasureMs, &loop, &QEventLoop::quit);
    loop.exec();
    window.runCommands()->pause();
    window.session().runner().waitForIdle();
    const double seconds = clock.nsecsElapsed() / 1e9;
    Rate rate;
    rate.stepsPerSecond = window.session().runner().snapshot().steps / seconds;
    rate.framesPerSecond = (window.valueTable()->paintCount() - paintsBefore) / seconds;
    return rate;
}
}  // namespace

TEST_F(GuiTest, FullSpeedOnTheCrawlerRepaintsAt30FpsAndLearnsAtHalfTheHeadlessSpeed) {
    ASSERT_EQ(session->rows() * session->cols(), 25);
    // Headless before and after the window's run, so a machine busy with something else affects both sides.
    const double headlessBefore = headlessStepsPerSecond(*session);
    const Rate window = windowRate(*this->window);
    const double headlessAfter = headlessStepsPerSecond(*session);
    const double headless = (headlessBefore + headlessAfter) / 2;
    const double share = headless > 0 ? window.stepsPerSecond / headless : 0;
    std::printf("[ figures  ] value table repaints: %.1f frames/s\n", window.framesPerSecond);
    std::printf("[ figures  ] learning: window %.0f steps/s, headless %.0f steps/s (%.0f and %.0f): %.0f %%\n",
                window.stepsPerSecond, headless, headlessBefore, headlessAfter, 100 * share);
    RecordProperty("frames_per_second", QString::number(window.framesPerSecond, 'f', 1).toStdString());
    RecordProperty("learning_share_percent", QString::number(100 * share, 'f', 0).toStdString());
    EXPECT_GE(window.framesPerSecond, 30.0);
    EXPECT_GE(share, 0.5);
}

}  // namespace crawlerlab::gui::testing

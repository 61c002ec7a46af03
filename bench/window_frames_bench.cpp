// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// The workbench's responsiveness figures (docs/performance.md, "The workbench at full speed"): the window as
// `crawlerlab` starts it (preset:flat, online value iteration) at 1280x800 on Qt's offscreen platform, in its
// real event loop. These are times, so they live here rather than in the tests (which count instead).
//   BM_FramesBaseline               value-table repaints per second during a timed run (the run controls' delay
//                                   between steps): every frame is drawn and learning costs next to nothing, so
//                                   this is what the frame timer gets on this machine at this moment
//   BM_FramesAtFullSpeed            the same during a full-speed run: the ratio is the share of the frames that
//                                   learning at full speed leaves (0.75 of the timer's 40 a second is 30)
//   BM_StepsBaseline                steps per second of the same plugins on a headless Runner
//   BM_StepsInTheWindowAtFullSpeed  steps per second of the window's full-speed run: the ratio is the share of the
//                                   headless speed that the window's learning keeps
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <memory>

#include "app/gui/run/run_commands.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/session/learning_session.h"
#include "app/gui/window/main_window.h"

namespace {

using namespace crawlerlab;
using namespace crawlerlab::gui;

const int kPeriodMs = 500;  // per iteration: about 20 frames, enough for a rate

void ensureApplication() {
    static int argc = 1;
    static char name[] = "crawlerlab_bench_window";
    static char* argv[] = {name, nullptr};
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication app(argc, argv);
}

/** The window on its session, started and shown as the GUI tests show it. */
struct Workbench {
    Workbench() : session(QStringList{QStringLiteral(CRAWLERLAB_PLUGIN_DIR)}), window(session) {
        started = window.startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration"));
        window.resize(1280, 800);
        window.show();
        QApplication::processEvents();
    }
    /** Runs the window's event loop for kPeriodMs with `start` running; adds the frames and steps it made. */
    void measure(void (RunCommands::*start)(), long long& frames, long long& steps) {
        const long long paintsBefore = window.valueTable()->paintCount();
        const long long stepsBefore = session.runner().snapshot().steps;
        (window.runCommands()->*start)();
        QEventLoop loop;
        QTimer::singleShot(kPeriodMs, &loop, &QEventLoop::quit);
        loop.exec();
        window.runCommands()->pause();
        session.runner().waitForIdle();
        frames += window.valueTable()->paintCount() - paintsBefore;
        steps += session.runner().snapshot().steps - stepsBefore;
    }
    LearningSession session;
    MainWindow window;
    bool started = false;
};

void windowRun(benchmark::State& state, void (RunCommands::*start)(), bool countFrames) {
    ensureApplication();
    Workbench bench;
    if (!bench.started) {
        state.SkipWithError("the window did not start on preset:flat with valueiteration");
        return;
    }
    long long frames = 0, steps = 0;
    for (auto _ : state) bench.measure(start, frames, steps);
    state.SetItemsProcessed(countFrames ? frames : steps);
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["steps"] = static_cast<double>(steps);
}

void BM_FramesBaseline(benchmark::State& state) {
    windowRun(state, &RunCommands::runTimed, true);
}

void BM_FramesAtFullSpeed(benchmark::State& state) {
    windowRun(state, &RunCommands::runFullSpeed, true);
}

void BM_StepsInTheWindowAtFullSpeed(benchmark::State& state) {
    windowRun(state, &RunCommands::runFullSpeed, false);
}

// The window's own setup (LearningSession::start), without a window.
void BM_StepsBaseline(benchmark::State& state) {
    ensureApplication();
    LearningSession session(QStringList{QStringLiteral(CRAWLERLAB_PLUGIN_DIR)});
    MainWindow window(session);  // the choice the window starts with, then the same plugins without it
    if (!window.startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration"))) {
        state.SkipWithError("the session did not start on preset:flat with valueiteration");
        return;
    }
    const SessionChoice& choice = session.choice();
    QString error;
    auto environment =
        session.registry().environmentPlugin(choice.environmentId)->create(choice.environmentParameters, &error);
    auto agent = session.registry().agentPlugin(choice.agentId)->create(choice.agentParameters, &error);
    if (!environment || !agent) {
        state.SkipWithError(error.toStdString().c_str());
        return;
    }
    environment->seed(choice.seed);
    agent->seed(choice.seed);
    Runner runner;
    RunnerOptions options;
    options.publishIntervalMs = 25;  // as often as the window's frames ask
    if (!runner.setup(std::move(environment), std::move(agent), options, &error)) {
        state.SkipWithError(error.toStdString().c_str());
        return;
    }
    for (auto _ : state) {
        runner.runContinuously(0);
        QThread::msleep(kPeriodMs);
        runner.pause();
        runner.waitForIdle();
    }
    state.SetItemsProcessed(runner.snapshot().steps);
}

BENCHMARK(BM_FramesBaseline)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FramesAtFullSpeed)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepsBaseline)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepsInTheWindowAtFullSpeed)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Responsiveness at full speed on the 5x5 crawler, by counts that no machine's speed or load can change: the
// window keeps painting frames while the run keeps stepping, paints per frame and not per step, and paints
// nothing once the run has stopped. The figures themselves (frames per second, the learning speed against a
// headless run) are times, measured by bench/window_frames_bench.cpp (docs/performance.md).
#include <vector>

#include "app/gui/run/run_commands.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/value_table_view.h"
#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, FullSpeedOnTheCrawlerPaintsFramesWhileItStepsAndNoneOncePaused) {
    ASSERT_EQ(session->rows() * session->cols(), 25);
    const ValueTableView& table = *window->valueTable();
    const int kFrames = 12;
    const long long paintsBefore = table.paintCount();
    window->runCommands()->runFullSpeed();

    // The step count the runner had when each new frame was seen painted. The time limit only ends a hang.
    std::vector<long long> stepsAtFrame;
    long long paintsSeen = paintsBefore;
    const bool painted = processUntil(
        [&] {
            if (table.paintCount() > paintsSeen) {
                paintsSeen = table.paintCount();
                stepsAtFrame.push_back(runner().snapshot().steps);
            }
            return static_cast<int>(stepsAtFrame.size()) >= kFrames || !runner().isRunning();
        },
        60000);
    const bool stillRunning = runner().isRunning();
    window->runCommands()->pause();
    settle();
    ASSERT_TRUE(painted) << "frames painted at full speed: " << stepsAtFrame.size();
    ASSERT_TRUE(stillRunning) << runner().snapshot().failure.toStdString();
    ASSERT_EQ(static_cast<int>(stepsAtFrame.size()), kFrames);

    // Learning goes on between the frames: painting never holds the run up.
    EXPECT_GT(stepsAtFrame.back(), stepsAtFrame.front());
    // Paints are coalesced into frames: never one per step (the window would then fall behind a fast run).
    const long long paints = table.paintCount() - paintsBefore;
    const long long steps = runner().snapshot().steps;
    EXPECT_LT(paints, steps) << paints << " paints for " << steps << " steps";

    // Stopped, the table is not repainted again and again: only a change is drawn. The last change is the frame
    // that shows the run stopped; its paint has been handled once the controls show it and events are through.
    ASSERT_TRUE(processUntil([&] { return !window->runControls()->showsRunning(); }, 10000));
    QApplication::processEvents();
    const long long paintsWhenIdle = table.paintCount();
    processFor(300);  // a dozen frame-timer ticks, however slowly they come
    EXPECT_EQ(table.paintCount(), paintsWhenIdle);
}

}  // namespace crawlerlab::gui::testing

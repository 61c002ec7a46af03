// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/screenshot_writer.h"

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QPixmap>
#include <QThread>
#include <cmath>

#include "app/gui/robot/robot_view.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/main_window.h"
#include "sdk/atomic_save.h"

namespace crawlerlab::gui {

namespace {
// A few thousand steps of Q-learning on the 5x5 crawler: enough for a readable Q table with some pairs untried.
const long long kQLearningSteps = 4000;
// Fitted value iteration: one iteration (50 training epochs) per step; 300 settle the flat surface.
const long long kNetworkIterations = 300;
// Value iteration on the crawler a few seconds into a lesson at the default delay.
const long long kEarlySteps = 30;
// Value iteration on the kinematic crawler (carpet) walks its gait after a few hundred steps.
const long long kRobotSteps = 1500;

// The value table alone is shot without the docks, so its cells are as large as in a lesson on a projector.
void showDocks(MainWindow& window, bool show) {
    window.editorDock()->setVisible(show);
    window.robotDock()->setVisible(show);
    if (show) {
        window.resizeDocks({window.editorDock()}, {470}, Qt::Horizontal);
        window.resizeDocks({window.editorDock(), window.robotDock()}, {500, 250}, Qt::Vertical);
    }
}

void settle(MainWindow& window) {
    QApplication::processEvents();
    window.refreshNow();
    QApplication::processEvents();
}
}  // namespace

bool ScreenshotWriter::runUntilCycleAverage(double average, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    window_.runCommands()->runFullSpeed();
    bool reached = false;
    while (clock.elapsed() < timeoutMs) {
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        window_.refreshNow();
        const ValueTableView& view = *window_.valueTable();
        if (view.hasCycle() && std::fabs(view.cycle().cycle.averageReward - average) < 1e-6) {
            reached = true;
            break;
        }
        QThread::msleep(5);
    }
    window_.runCommands()->pause();
    window_.session().runner().waitForIdle();
    settle(window_);
    return reached;
}

void ScreenshotWriter::runSteps(long long steps) {
    window_.session().runner().run(steps);
    while (!window_.session().runner().waitForIdle(20)) QApplication::processEvents();
    settle(window_);
}

bool ScreenshotWriter::save(QWidget& widget, const QString& path, QString* error) {
    QApplication::processEvents();
    QBuffer png;
    png.open(QIODevice::WriteOnly);
    QString reason;
    if (!widget.grab().save(&png, "PNG") || !writeFileAtomically(path, png.data(), &reason)) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "cannot write %1").arg(path);
        if (error && !reason.isEmpty()) *error += QStringLiteral(": ") + reason;
        return false;
    }
    written_.append(path);
    return true;
}

bool ScreenshotWriter::writeAll(const QString& directory, QString* error) {
    if (!QDir().mkpath(directory)) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "cannot create %1").arg(directory);
        return false;
    }
    const QDir dir(directory);
    window_.resize(1280, 800);
    window_.show();
    settle(window_);
    showDocks(window_, false);
    settle(window_);
    // The first steps: all actions tied, most of them untried (dashed arrows).
    runSteps(kEarlySteps);
    if (!save(*window_.valueTable(), dir.filePath(QStringLiteral("value-table-early.png")), error)) return false;
    // The classroom demo after learning: the flat surface's optimal gait, ⊙ on its ten states.
    runUntilCycleAverage(0.4, 30000);
    if (!save(*window_.valueTable(), dir.filePath(QStringLiteral("value-table.png")), error)) return false;
    showDocks(window_, true);
    settle(window_);
    if (!save(window_, dir.filePath(QStringLiteral("main-window.png")), error)) return false;
    if (!save(*window_.editorDock(), dir.filePath(QStringLiteral("reward-editor.png")), error)) return false;
    showDocks(window_, false);

    if (!window_.chooseAlgorithm(QStringLiteral("qlearning"))) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "the qlearning plugin is not loaded");
        return false;
    }
    runSteps(kQLearningSteps);
    window_.valueTable()->setShowQ(true);
    settle(window_);
    if (!save(*window_.valueTable(), dir.filePath(QStringLiteral("value-table-q.png")), error)) return false;
    window_.valueTable()->setShowQ(false);

    // The neural V-function (nnapprox, fitted value iteration with iRprop+ by default): V comes from the
    // network, so the table shows what the approximation learned.
    if (!window_.chooseAlgorithm(QStringLiteral("nnapprox"))) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "the nnapprox plugin is not loaded");
        return false;
    }
    runSteps(kNetworkIterations);
    if (!save(*window_.valueTable(), dir.filePath(QStringLiteral("value-table-nnapprox.png")), error)) return false;
    return writeRobot(dir.filePath(QStringLiteral("robot-view.png")), error);
}

bool ScreenshotWriter::writeRobot(const QString& path, QString* error) {
    if (!window_.chooseAlgorithm(QStringLiteral("valueiteration")) || !window_.chooseCrawler(QStringLiteral("carpet"))) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "the crawler plugin is not loaded");
        return false;
    }
    showDocks(window_, true);
    settle(window_);
    // Learned a gait, then one more step caught in the middle of its move, so the arm is seen pushing.
    runSteps(kRobotSteps);
    runSteps(1);
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < RobotView::moveDurationMs() / 2) QApplication::processEvents(QEventLoop::AllEvents, 5);
    return save(*window_.robotDock(), path, error);
}

}  // namespace crawlerlab::gui

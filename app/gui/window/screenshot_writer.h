// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The user guide's screenshots, taken with QWidget::grab() so they work
// offscreen: the window at 1280x800 with the learned crawler gait, and the
// value table early in a run, in its V view and (with Q-learning) its Q view,
// the reward editor, and the robot view of the kinematic crawler.
#include <QString>
#include <QStringList>

class QWidget;

namespace crawlerlab::gui {

class MainWindow;

class ScreenshotWriter {
public:
    explicit ScreenshotWriter(MainWindow& window) : window_(window) {}

    /**
     * Runs at full speed until the value table's policy cycle reaches `average`
     * reward per step, or `timeoutMs` passes; pauses either way. Returns
     * whether the cycle was reached. Keeps the event loop turning meanwhile.
     */
    bool runUntilCycleAverage(double average, int timeoutMs);

    /** Runs exactly `steps` steps and waits for them, with the event loop turning. */
    void runSteps(long long steps);

    /**
     * Writes value-table-early.png (30 steps in), main-window.png and value-table.png (the optimal gait) and
     * value-table-q.png (Q-learning), reward-editor.png (the editor dock of the main window) and robot-view.png
     * (the kinematic crawler on carpet mid-move) into `directory`; false and `error` on failure.
     */
    bool writeAll(const QString& directory, QString* error);

    /**
     * Writes learning-curves.png (the curves dock after a run of the classroom default) and experiment-dialog.png
     * (Run → Experiment… with a finished γ sweep) into `directory`; false and `error` on failure.
     */
    bool writeReports(const QString& directory, QString* error);

    /** The files writeAll() and writeReports() wrote. */
    QStringList written() const { return written_; }

private:
    bool save(QWidget& widget, const QString& path, QString* error);
    bool writeRobot(const QString& path, QString* error);

    MainWindow& window_;
    QStringList written_;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The paper's run controls: "Next iteration" (one step), a timed run with a
// delay slider, full CPU speed, pause and reset, with the step and episode
// counters. The actions carry the keyboard shortcuts and also go in the menus.
// They flow onto as many rows as the width needs, so no label is cut in any
// language. An action that cannot act now is disabled and says why in its
// "unavailable" property, which the window shows when its key is pressed.
#include <QWidget>

class QAction;
class QLabel;
class QSlider;

namespace crawlerlab::gui {

class RunControls : public QWidget {
    Q_OBJECT

public:
    explicit RunControls(QWidget* parent = nullptr);

    QAction* nextAction() const { return next_; }
    /** Runs with the slider's delay; pauses when already running (Space toggles). */
    QAction* runAction() const { return run_; }
    /** Full speed, also from a run with a delay. */
    QAction* fullSpeedAction() const { return fullSpeed_; }
    QAction* pauseAction() const { return pause_; }
    QAction* resetAction() const { return reset_; }
    QList<QAction*> actions() const;
    QSlider* delaySlider() const { return delay_; }

    int delayMs() const;
    void setDelayMs(int delayMs);

    /** Enables what makes sense while running (at full speed or not) or idle. */
    void setRunning(bool running, bool fullSpeed = false);
    /** What setRunning() was last told. */
    bool showsRunning() const { return running_; }
    void showCounters(long long steps, long long episodes);

    QString stepText() const;
    QString episodeText() const;

    /** The property of a disabled action that says why it does nothing now. */
    static const char* unavailableProperty() { return "unavailable"; }

signals:
    void delayChanged(int delayMs);

private:
    QAction* makeAction(const QString& text, const QKeySequence& shortcut, const QString& help);

    QAction *next_, *run_, *fullSpeed_, *pause_, *reset_;
    QSlider* delay_;
    QLabel* delayText_;
    QLabel* steps_;
    QLabel* episodes_;
    bool running_ = false;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the run controls' Next, Run, Full speed and Pause do to the runner: one step, a run with the slider's
// delay between steps (Space toggles it), a run at full CPU speed, a pause. Not a widget: the controls are the
// buttons, this is what they do, and what happened is told by statusMessage(). Reset builds a new run, which
// is the window's part.
#include <QObject>

#include "app/gui/run/stuck_call_watch.h"

namespace crawlerlab {
class Runner;
}

namespace crawlerlab::gui {

class RunControls;

class RunCommands : public QObject {
    Q_OBJECT

public:
    /** Connects `controls`' actions and delay slider to `runner`. */
    RunCommands(Runner& runner, RunControls& controls, QObject* parent = nullptr);

    /** Running at full speed, as Full speed started it; a run that starts over under it goes on the same way. */
    bool isFullSpeed() const { return fullSpeed_; }
    /** The run stopped without Pause (it failed, or another one was built): not at full speed any more. */
    void forgetFullSpeed() { fullSpeed_ = false; }
    /** The runner's plugin call that stands still, if one does (the window looks at it every frame). */
    StuckCallWatch& stuckCall() { return stuckCall_; }

public slots:
    void step();
    void runTimed();
    void runOrPause();
    void runFullSpeed();
    void pause();

signals:
    void statusMessage(const QString& message);

private:
    Runner& runner_;
    RunControls& controls_;
    StuckCallWatch stuckCall_;
    bool fullSpeed_ = false;
};

}  // namespace crawlerlab::gui

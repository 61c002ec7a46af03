// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/run_commands.h"

#include <QAction>

#include "app/gui/run/run_controls.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

RunCommands::RunCommands(Runner& runner, RunControls& controls, QObject* parent)
    : QObject(parent), runner_(runner), controls_(controls), stuckCall_(runner) {
    connect(controls_.nextAction(), &QAction::triggered, this, &RunCommands::step);
    connect(controls_.runAction(), &QAction::triggered, this, &RunCommands::runOrPause);
    connect(controls_.fullSpeedAction(), &QAction::triggered, this, &RunCommands::runFullSpeed);
    connect(controls_.pauseAction(), &QAction::triggered, this, &RunCommands::pause);
    connect(&controls_, &RunControls::delayChanged, this, [this](int ms) {
        if (!fullSpeed_ && runner_.isLearning()) runner_.setDelay(ms);
    });
}

// Learning, not merely busy: an edit on its way to the agent keeps the runner busy for a moment, and a key
// pressed then means what it says (Space runs, N steps).
void RunCommands::step() {
    if (runner_.isLearning()) return;
    runner_.step();
}

void RunCommands::runTimed() {
    fullSpeed_ = false;
    stuckCall_.forgetAside();
    runner_.runContinuously(controls_.delayMs());
    // At once, not at the next frame: Pause must be usable the moment a run starts.
    controls_.setRunning(true, false);
    emit statusMessage(tr("Running with %1 ms between steps").arg(controls_.delayMs()));
}

void RunCommands::runOrPause() {
    if (runner_.isLearning()) {
        pause();
    } else {
        runTimed();
    }
}

void RunCommands::runFullSpeed() {
    if (fullSpeed_ && runner_.isLearning()) return;
    // From a run with a delay too: the runner takes the new delay between two steps, nothing is lost.
    fullSpeed_ = true;
    stuckCall_.forgetAside();
    runner_.runContinuously(0);
    controls_.setRunning(true, true);
    emit statusMessage(tr("Running at full speed"));
}

void RunCommands::pause() {
    fullSpeed_ = false;
    runner_.pause();
    // In a call that stands still the runner pauses only when it returns; until then the run is not paused.
    if (stuckCall_.isStuck()) {
        stuckCall_.notePauseWaits();
        emit statusMessage(stuckCall_.note());
        return;
    }
    emit statusMessage(tr("Paused"));
}

}  // namespace crawlerlab::gui

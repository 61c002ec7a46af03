// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Tells a plugin call that stands still from a run that is merely slow. A student's act() with an endless loop
// holds the runner's thread until the plugin's own time limit (the python plugin's time_limit, 10 s by default)
// ends the call: meanwhile no snapshot comes, so without this the window would show the steps of the last one
// (none, when the run had just begun) and say nothing. The window's frames look at the runner's live call
// (Runner::liveCall); one that has not moved for a second is stuck, and the note says which and for how long.
// Commands that would wait for the runner (Reset, another world) are refused while it is; Pause is taken and
// done when the call returns; the note says which. Only the calls on the runner's thread are watched: the
// agent's construction and the first snapshot at a start (Runner::setup) run on the window's, which waits them out.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QString>
#include <cstdint>

namespace crawlerlab {
class Runner;
}

namespace crawlerlab::gui {

class StuckCallWatch {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::gui::StuckCallWatch)

public:
    /** A call that has not returned for this long is stuck: far beyond any step, even a robot's over its radio. */
    static constexpr int kStuckAfterMs = 1000;

    explicit StuckCallWatch(const Runner& runner) : runner_(runner) {}

    /** Looks at the runner's call again (each frame); forgets the asides when the call moved on. */
    void look();
    bool isStuck() const;
    /** For how long the stuck call has not returned, in whole seconds. */
    int stuckSeconds() const;
    /** The steps done before the stuck call (the counter's). */
    long long stepsDone() const { return steps_; }

    /** Who the note names: the plugins' ids, and the time limit that ends the call (seconds; 0 when none). */
    void setNames(const QString& agentId, const QString& environmentId, double timeLimitSeconds);
    /** Pause was pressed during the stuck call: the runner pauses when it returns, and the note says so. */
    void notePauseWaits() { aside_ = Aside::PauseWaits; }
    bool pauseWaits() const { return aside_ == Aside::PauseWaits; }
    /** A command that waits for the runner was refused, and the note says so. */
    void noteRefused() { aside_ = Aside::Refused; }
    /** The run was started again (Run, Full speed) after a Pause that waited. */
    void forgetAside() { aside_ = Aside::None; }

    /**
     * "The agent python has not returned from act() for 3 s (time limit 10 s); the run goes on when it returns",
     * or with the aside of Pause or of a refused command. Empty when no call is stuck.
     */
    QString note() const;

private:
    enum class Aside { None, PauseWaits, Refused };

    const Runner& runner_;
    std::uint32_t sequence_ = 0;
    bool inCall_ = false;
    long long steps_ = 0;
    const char* function_ = "";
    bool agent_ = true;
    QElapsedTimer since_;  ///< since the call was first seen
    Aside aside_ = Aside::None;
    QString agentId_;
    QString environmentId_;
    double timeLimit_ = 0;
};

}  // namespace crawlerlab::gui

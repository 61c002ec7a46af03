// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The agent-environment loop on its own thread (docs/architecture.md, "One learning
// step"): single step, N steps, timed, full speed, pause; episodes and
// non-episodic tasks; a metric log; snapshots published for views without
// ever blocking the loop on them. The CLI and the GUI drive this one runner;
// each step, with its checks and messages, is the Stepper's (stepper.h).
#include <QObject>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "sdk/plugin/agent.h"
#include "sdk/runner/metric_log.h"
#include "sdk/runner/stepper.h"

namespace crawlerlab {

struct RunnerOptions {
    long long episodeStepLimit = 0;  ///< an episode is cut off after this many steps; 0: never (a crawler)
    int movingAverageWindow = 50;
    int publishIntervalMs = 33;  ///< at most ~30 snapshots per second while running
    /// At least this many of the newest step rows are kept (older ones go in whole batches). 100000 rows
    /// are 4.8 MB; storing every step of a long full-speed run would cost more in page faults than learning.
    long long metricCapacity = 100000;
    PluginNames names;  ///< the plugins' ids, for the failure messages
};

/** A consistent copy of the run, taken by the runner between two steps. */
struct RunSnapshot {
    AgentSnapshot agent;
    core::StateId state = core::kNoState;  ///< where the next action will be taken
    long long steps = 0;
    long long episodes = 0;
    double cumulative = 0;
    double movingAverage = 0;
    bool running = false;
    QString failure;  ///< why the run stopped, when a plugin failed
};

class CRAWLERLAB_SDK_EXPORT Runner : public QObject {
    Q_OBJECT

public:
    explicit Runner(QObject* parent = nullptr);
    ~Runner() override;

    /**
     * Takes over `environment` and `agent`, resets both and clears the log.
     * Waits until the runner is idle first. Returns false and sets `error`
     * when the agent refuses the environment or a plugin fails at the start
     * (its reset or its first snapshot).
     */
    bool setup(std::unique_ptr<Environment> environment, std::unique_ptr<Agent> agent, const RunnerOptions& options,
               QString* error);
    /**
     * After a setup() that returned false: true when a plugin failed (threw, or gave a broken first snapshot),
     * false when the agent refused the environment. The command line tells a run-time failure from a bad choice
     * of plugins by it.
     */
    bool failedAtStart() const { return failedAtStart_; }

    /** Forgets what the agent learned and starts over (the same environment and agent). */
    bool reset(QString* error = nullptr);

    /**
     * Waits until idle, then destroys the environment and the agent, so that what they hold (a robot's port, which
     * opens once) is let go before the next setup() builds their successors. Nothing runs until that setup().
     */
    void release();

    /** Runs `steps` more steps, then idles. step() is run(1). */
    void run(long long steps);
    void step() { run(1); }

    /** Runs at full speed until `episodes` more episodes have ended (or pause()). */
    void runEpisodes(long long episodes);

    /** Runs until pause(): `delayMs` between steps, 0 for full speed. */
    void runContinuously(int delayMs);

    /** Changes the delay of a continuous run while it runs. */
    void setDelay(int delayMs);

    /** Stops after the step in progress; nothing is lost or done twice. */
    void pause();

    /** Blocks until the runner is idle; false on timeout. */
    bool waitForIdle(int timeoutMs = -1);

    bool isRunning() const;
    /**
     * A run is under way: continuous, or steps or episodes still to go. Unlike isRunning(), a posted task (a
     * world edit, a parameter) is not a run: the window asks before it discards a run, not an edit in flight.
     */
    bool isLearning() const;

    /**
     * Runs `task` on the runner's thread between two steps (parameters
     * changed while learning runs, world edits). Runs even while idle. The task
     * reaches the plugins through the stepper's guarded calls: a plugin that
     * throws there stops the run like a failed step (failed() is emitted).
     */
    void post(std::function<void(Stepper&)> task);

    /**
     * The environment, for reading its model (e.g. the true rewards a learned
     * cycle is measured with). Only while the runner is idle; null before setup().
     */
    const Environment* environment() const { return environment_.get(); }

    /**
     * The plugin call the runner's thread is in now, read without waiting for it: a window tells by it a call
     * that stands still (an endless loop in an agent's act()) and the steps done before it.
     */
    const plugin_calls::LiveCall& liveCall() const { return liveCall_; }

    /** The last published snapshot. */
    RunSnapshot snapshot() const;

    /** The published metric log: complete whenever the runner is idle. */
    MetricLog metrics() const;
    /** The published learning curves of the whole run (bounded: a few hundred kilobytes at any length). */
    MetricCurves curves() const;
    std::vector<StepMetrics> stepsAfter(long long step) const;

signals:
    /** A new snapshot is available (from the runner's thread; connect queued). */
    void published();
    /** The run stopped: the steps were done, pause() was called, or a plugin failed. */
    void becameIdle();
    /** A plugin threw, returned an unavailable action, or produced NaN; the run stopped. */
    void failed(const QString& message);

private:
    void workerLoop();
    /** False when the agent's snapshot failed (the stepper's failure says why); the last good one stays. */
    bool publish(bool running);
    void fail(const QString& message);
    bool hasWorkLocked() const { return continuous_ || budget_ > 0 || episodeTarget_ != 0 || !tasks_.empty(); }

    std::unique_ptr<Environment> environment_;
    std::unique_ptr<Agent> agent_;
    RunnerOptions options_;

    // Owned by the worker thread while it runs. log_ holds only the rows not yet published.
    MetricLog log_;
    plugin_calls::LiveCall liveCall_;
    Stepper stepper_;
    bool failedAtStart_ = false;

    // Commands, under mutex_.
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::deque<std::function<void(Stepper&)>> tasks_;
    long long budget_ = 0;
    bool continuous_ = false;
    int delayMs_ = 0;
    long long episodeTarget_ = 0;  ///< run until the log has this many episodes; 0 for none
    bool busy_ = false;
    bool quit_ = false;
    std::atomic<unsigned> generation_{0};  ///< bumped by every command; checked between steps

    // What readers see, under publishMutex_.
    mutable std::mutex publishMutex_;
    RunSnapshot published_;
    MetricLog sharedLog_;

    std::thread worker_;
};

}  // namespace crawlerlab

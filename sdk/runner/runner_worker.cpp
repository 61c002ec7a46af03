// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The runner's thread: waits for commands, runs steps between them, and
// publishes snapshots at a bounded rate.
#include <chrono>

#include "sdk/runner/runner.h"

namespace crawlerlab {

using Clock = std::chrono::steady_clock;

namespace {
// 16 Ki rows are 768 KB: handed to the shared log at least that often, so the
// rows the worker writes stay in cache; snapshots still go out at most ~30/s.
const size_t kRowsPerHandOver = 16384;
}  // namespace

void Runner::workerLoop() {
    for (;;) {
        std::deque<std::function<void(Stepper&)>> tasks;
        long long budget, episodeTarget;
        bool continuous;
        int delayMs;
        unsigned seen;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this] { return quit_ || hasWorkLocked() || busy_; });
            if (quit_) return;
            tasks.swap(tasks_);
            // A negative target is a request for that many more episodes than there are now.
            if (episodeTarget_ < 0) episodeTarget_ = static_cast<long long>(log_.episodes().size()) - episodeTarget_;
            episodeTarget = episodeTarget_;
            budget = budget_;
            continuous = continuous_;
            delayMs = delayMs_;
            seen = generation_.load();
        }
        long long done = 0;
        bool failed = false;
        // A task's plugin call that throws stops the run as a failed step would; the tasks after it still run
        // (they are the GUI's edits, each guarded on its own).
        for (auto& task : tasks) {
            if (!environment_ || !agent_) continue;
            stepper_.clearFailure();
            task(stepper_);
            if (!stepper_.failure().isEmpty()) {
                fail(stepper_.failure());
                failed = true;
            }
        }
        if (environment_ && agent_ && !failed) {
            auto lastPublish = Clock::now();
            auto lastLook = lastPublish;
            const auto interval = std::chrono::milliseconds(options_.publishIntervalMs);
            // At full speed the clock is read every (lookMask + 1)-th step: reading it costs more than a tabular
            // step, so the stride grows to 64 while steps are quick; a slow step (a robot's move over its
            // radio) brings it back to every step, or a slow robot's window would wait 64 moves for a frame.
            unsigned lookMask = 0;
            const auto episodesLeft = [&] {
                return episodeTarget > 0 && static_cast<long long>(log_.episodes().size()) < episodeTarget;
            };
            while ((continuous || done < budget || episodesLeft()) &&
                   generation_.load(std::memory_order_relaxed) == seen) {
                if (stepper_.step(log_).status == StepReport::Status::Failed) {
                    fail(stepper_.failure());
                    failed = true;
                    break;
                }
                ++done;
                bool due = false;
                if (delayMs > 0 || (done & lookMask) == 0) {
                    const auto now = Clock::now();
                    if (now - lastLook < interval / 8)
                        lookMask = lookMask < 63 ? lookMask * 2 + 1 : 63;
                    else
                        lookMask = 0;
                    lastLook = now;
                    due = now - lastPublish >= interval;
                }
                if (due) {
                    if (!publish(true)) {
                        fail(stepper_.failure());
                        failed = true;
                        break;
                    }
                    lastPublish = Clock::now();
                } else if (log_.rowCount() >= kRowsPerHandOver) {
                    std::lock_guard<std::mutex> lock(publishMutex_);
                    log_.moveRowsTo(sharedLog_);
                }
                if (delayMs > 0) {
                    std::unique_lock<std::mutex> lock(mutex_);
                    wake_.wait_for(lock, std::chrono::milliseconds(delayMs),
                                   [this, seen] { return quit_ || generation_.load() != seen; });
                }
            }
        }

        bool nowIdle;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            budget_ = budget_ > done ? budget_ - done : 0;
            if (episodeTarget_ > 0 && static_cast<long long>(log_.episodes().size()) >= episodeTarget_)
                episodeTarget_ = 0;
            if (failed || !environment_ || !agent_) {
                budget_ = 0;
                continuous_ = false;
                episodeTarget_ = 0;
            }
            nowIdle = !hasWorkLocked();
        }
        if (nowIdle) {
            if (!publish(false) && !failed) fail(stepper_.failure());
            {
                std::lock_guard<std::mutex> lock(mutex_);
                // A command may have arrived while publishing; then the loop goes on.
                if (hasWorkLocked()) continue;
                busy_ = false;
            }
            idle_.notify_all();
            emit becameIdle();
        }
    }
}

bool Runner::publish(bool running) {
    RunSnapshot s;
    // A snapshot that throws or does not fit the grid is never published: the views keep the last good one.
    const bool good = !agent_ || stepper_.snapshot(s.agent);
    s.state = stepper_.state();
    s.steps = log_.steps();
    s.episodes = static_cast<long long>(log_.episodes().size());
    s.cumulative = log_.cumulative();
    s.movingAverage = log_.movingAverage();
    s.running = running;
    std::lock_guard<std::mutex> lock(publishMutex_);
    s.failure = published_.failure;
    if (!good) s.agent = std::move(published_.agent);
    published_ = std::move(s);
    log_.moveRowsTo(sharedLog_);
    log_.copyCurvesTo(sharedLog_);
    emit published();
    return good;
}

void Runner::fail(const QString& message) {
    {
        std::lock_guard<std::mutex> lock(publishMutex_);
        published_.failure = message;
    }
    emit failed(message);
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/runner.h"

#include <chrono>
#include <exception>
#include <limits>

namespace crawlerlab {

using Clock = std::chrono::steady_clock;

Runner::Runner(QObject* parent) : QObject(parent) {
    stepper_.showCallsIn(&liveCall_);
    worker_ = std::thread([this] { workerLoop(); });
}

Runner::~Runner() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
        ++generation_;
    }
    wake_.notify_all();
    worker_.join();
}

bool Runner::setup(std::unique_ptr<Environment> environment, std::unique_ptr<Agent> agent, const RunnerOptions& options,
                   QString* error) {
    pause();
    waitForIdle();
    // The worker is idle and waits for a command, so the objects can be swapped here.
    std::lock_guard<std::mutex> lock(mutex_);
    environment_ = std::move(environment);
    agent_ = std::move(agent);
    options_ = options;
    // The worker's own log only holds the rows until the next publish, so it never drops any.
    log_ = MetricLog(options.movingAverageWindow, std::numeric_limits<long long>::max());
    {
        std::lock_guard<std::mutex> p(publishMutex_);
        sharedLog_ = MetricLog(options.movingAverageWindow, options.metricCapacity);
        published_ = RunSnapshot();
    }
    stepper_.attach(*environment_, *agent_, options.episodeStepLimit, options.names);
    // A broken snapshot would reach every view: the first one is taken now, and a failure refuses the setup.
    failedAtStart_ = false;
    if (!stepper_.begin(error) || !publish(false)) {
        failedAtStart_ = !stepper_.failure().isEmpty();
        if (error && failedAtStart_) *error = stepper_.failure();
        agent_.reset();
        return false;
    }
    return true;
}

void Runner::release() {
    pause();
    waitForIdle();
    std::lock_guard<std::mutex> lock(mutex_);
    // The worker checks for both before it uses the stepper, which still names them.
    agent_.reset();
    environment_.reset();
}

bool Runner::reset(QString* error) {
    pause();
    waitForIdle();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!agent_ || !environment_) return false;
    if (!stepper_.begin(error)) return false;
    log_.clear();
    {
        std::lock_guard<std::mutex> p(publishMutex_);
        sharedLog_.clear();
        published_.failure.clear();
    }
    if (publish(false)) return true;
    if (error) *error = stepper_.failure();
    return false;
}

void Runner::run(long long steps) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        budget_ += steps;
        busy_ = true;
        ++generation_;
    }
    wake_.notify_all();
}

void Runner::runEpisodes(long long episodes) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        // The worker owns the log; the target is relative to what it has done when it next looks.
        episodeTarget_ = -episodes;
        busy_ = true;
        ++generation_;
    }
    wake_.notify_all();
}

void Runner::runContinuously(int delayMs) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        continuous_ = true;
        delayMs_ = delayMs;
        busy_ = true;
        ++generation_;
    }
    wake_.notify_all();
}

void Runner::setDelay(int delayMs) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        delayMs_ = delayMs;
        ++generation_;
    }
    wake_.notify_all();
}

void Runner::pause() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        budget_ = 0;
        continuous_ = false;
        episodeTarget_ = 0;
        ++generation_;
    }
    wake_.notify_all();
}

void Runner::post(std::function<void(Stepper&)> task) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        tasks_.push_back(std::move(task));
        busy_ = true;
        ++generation_;
    }
    wake_.notify_all();
}

bool Runner::waitForIdle(int timeoutMs) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto idle = [this] { return !busy_; };
    if (timeoutMs < 0) {
        idle_.wait(lock, idle);
        return true;
    }
    return idle_.wait_for(lock, std::chrono::milliseconds(timeoutMs), idle);
}

bool Runner::isRunning() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return busy_;
}

bool Runner::isLearning() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return continuous_ || budget_ > 0 || episodeTarget_ != 0;
}

RunSnapshot Runner::snapshot() const {
    std::lock_guard<std::mutex> lock(publishMutex_);
    return published_;
}

MetricLog Runner::metrics() const {
    std::lock_guard<std::mutex> lock(publishMutex_);
    return sharedLog_;
}

MetricCurves Runner::curves() const {
    std::lock_guard<std::mutex> lock(publishMutex_);
    return sharedLog_.curves();
}

std::vector<StepMetrics> Runner::stepsAfter(long long step) const {
    std::lock_guard<std::mutex> lock(publishMutex_);
    return sharedLog_.stepsAfter(step);
}

}  // namespace crawlerlab

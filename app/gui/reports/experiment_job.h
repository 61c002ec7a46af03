// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An experiment run off the GUI thread: app/experiment's ExperimentRunner on a worker thread (which uses the
// machine's cores for the runs), progress and the end delivered as signals, queued to the receiver's thread.
#include <QObject>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "app/experiment/experiment_runner.h"

namespace crawlerlab::gui {

class ExperimentJob : public QObject {
    Q_OBJECT

public:
    /** `registry` must have scanned its plugins and outlive the job. */
    explicit ExperimentJob(const PluginRegistry& registry, QObject* parent = nullptr);
    /** Cancels a run in progress and waits for it. */
    ~ExperimentJob() override;

    /** Checks `spec` and starts it; false and `error` when it is invalid or a run is in progress. */
    bool start(const ExperimentSpec& spec, int threads, QString* error);
    /** Stops after the runs under way (each run stops at its next step); finished() follows. */
    void cancel();
    bool isRunning() const { return running_; }

    /** The last run's results, after finished(); cancelled ones hold the runs that ended. */
    const std::optional<ExperimentResults>& results() const { return results_; }
    QString error() const { return error_; }

signals:
    /** `done` of `total` runs have ended (queued from the worker thread). */
    void progressed(int done, int total);
    /** The run ended, completely or cancelled; results() and error() tell which. */
    void finished();

private:
    void collect();

    const PluginRegistry& registry_;
    ExperimentRunner runner_;
    std::thread worker_;
    std::atomic<bool> running_{false};
    std::atomic<bool> cancelRequested_{false};
    std::mutex mutex_;
    std::optional<ExperimentResults> pending_;
    QString pendingError_;
    std::optional<ExperimentResults> results_;
    QString error_;
};

}  // namespace crawlerlab::gui

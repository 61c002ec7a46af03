// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/reports/experiment_job.h"

#include <QMetaObject>

namespace crawlerlab::gui {

ExperimentJob::ExperimentJob(const PluginRegistry& registry, QObject* parent)
    : QObject(parent), registry_(registry), runner_(registry) {}

ExperimentJob::~ExperimentJob() {
    cancel();
    if (worker_.joinable()) worker_.join();
}

bool ExperimentJob::start(const ExperimentSpec& spec, int threads, QString* error) {
    if (running_) {
        if (error) *error = tr("an experiment is running");
        return false;
    }
    if (!runner_.check(spec, error)) return false;
    if (worker_.joinable()) worker_.join();
    running_ = true;
    cancelRequested_ = false;
    results_.reset();
    error_.clear();
    worker_ = std::thread([this, spec, threads] {
        ExperimentOptions options;
        options.threads = threads;
        options.progress = [this](int done, int total) {
            // run() clears the runner's flag as it starts: a cancel asked for before that is passed on here.
            if (cancelRequested_) runner_.cancel();
            emit progressed(done, total);
        };
        QString why;
        std::optional<ExperimentResults> results = runner_.run(spec, options, &why);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            pending_ = std::move(results);
            pendingError_ = why;
        }
        QMetaObject::invokeMethod(this, &ExperimentJob::collect, Qt::QueuedConnection);
    });
    return true;
}

void ExperimentJob::cancel() {
    cancelRequested_ = true;
    runner_.cancel();
}

void ExperimentJob::collect() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        results_ = std::move(pending_);
        pending_.reset();
        error_ = pendingError_;
    }
    if (worker_.joinable()) worker_.join();
    running_ = false;
    emit finished();
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Runs every (value, seed) pair of an experiment on a pool of threads. Each run has its own environment
// and agent from the plugins, seeded by the run's seed only, and writes only its own slot of the results:
// the numbers are the same whatever the thread count and the order the runs finish in.
#include <atomic>
#include <functional>
#include <optional>

#include "app/experiment/experiment_results.h"
#include "sdk/plugin/registry.h"

namespace crawlerlab {

struct ExperimentOptions {
    int threads = 0;  ///< 0: one per core (std::thread::hardware_concurrency)
    /// Called after each finished run with (runs done, runs in all), from a worker thread, one call at a time.
    std::function<void(int, int)> progress;
    bool keepSnapshots = true;  ///< keep each run's final AgentSnapshot (the policy/V/Q exports need it)
};

/**
 * The bytes an experiment's results hold at their largest: every step row of every run (steps.csv and the
 * curves need them), the summary's copy of each run's moving average and the bands, and the greedy cycle's
 * measurements. 0 for a spec counted in episodes, whose length is not known before it runs.
 */
double estimatedMemoryBytes(const ExperimentSpec& spec);

/** The memory an experiment may keep: three quarters of the machine's physical memory. */
double memoryForExperiments();

class ExperimentRunner {
public:
    /** `registry` must have scanned its plugins and outlive the runner. */
    explicit ExperimentRunner(const PluginRegistry& registry) : registry_(registry) {}

    /**
     * Checks the spec against the plugins (ids and parameters of every value) without running anything.
     * Returns false and sets `error` naming the key, e.g. "sweep.values[2]: parameter 'gamma': ...". `pluginFault`
     * (optional) says whether a plugin failed (did not load, threw, or broke a rule at the start): a run-time
     * failure, where anything else is a mistake in the file.
     */
    bool check(const ExperimentSpec& spec, QString* error, bool* pluginFault = nullptr) const;

    /**
     * Runs the experiment; blocks until every run is done or cancel() was called (then the results hold the
     * runs that finished and `cancelled` is set). Returns nothing and sets `error` when check() fails.
     */
    std::optional<ExperimentResults> run(const ExperimentSpec& spec, const ExperimentOptions& options, QString* error);

    /** Whether the last run() stopped before any run because a plugin failed (check()'s `pluginFault`). */
    bool stoppedByAPluginAtTheStart() const { return pluginFaultAtTheStart_; }

    /** Stops a run() in progress: each run under way stops at its next step; any thread. */
    void cancel() { cancelled_ = true; }

private:
    void runOne(const ExperimentSpec& spec, const std::vector<double>& optimal, int valueIndex, uint32_t seed,
                bool keepSnapshot, RunResult& out);

    const PluginRegistry& registry_;
    std::atomic<bool> cancelled_{false};
    bool pluginFaultAtTheStart_ = false;
};

}  // namespace crawlerlab

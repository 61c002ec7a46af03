// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a grader's worker process does with a student's agent: load it the way `crawlerlab-cli learn` does
// (sdk/plugin/plugin_choice.h: a plugin file or a Python script), run it on a world through the SDK's stepper
// once per seed, and hand back what it believes at the end. The verdict is reached in the grader's process, from
// these results, so a student's code never runs beside the planner that checks it.
#include <QByteArray>
#include <QString>
#include <optional>
#include <vector>

#include "sdk/plugin/parameter.h"
#include "sdk/world.h"

namespace crawlerlab::grading {

struct RunRequest {
    uint32_t seed = 1;
    long long steps = 0;     ///< steps to take, or
    long long episodes = 0;  ///< episodes to finish; both 0: the agent's tables right after reset()
};

struct RunResult {
    QString failure;             ///< why the run stopped early (the stepper's message); empty when it finished
    std::vector<double> values;  ///< V(s); NaN for a value that is not a number
    std::vector<int> policy;     ///< the greedy actions of each state, as an action mask
    std::vector<double> q;       ///< Q(s,a) at s * 4 + a, or empty
    long long steps = 0;
    long long episodes = 0;
    double totalReward = 0;
    QString actionsDigest;  ///< a hash of every (state, action, next state) taken, to compare two runs
};

struct WorkerJob {
    World world;
    QString algorithm;        ///< a plugin file or a script, as --algorithm takes it
    ParameterSet parameters;  ///< the agent's parameters (texts, as --set gives them)
    std::vector<RunRequest> runs;
    long long episodeStepLimit = 0;  ///< an episode is cut off after this many steps; 0 for never
};

QByteArray jobToJson(const WorkerJob& job);
std::optional<WorkerJob> jobFromJson(const QByteArray& json, QString* error);

/** The results, or the reason the agent could not be set up at all (`setupError`). */
QByteArray resultsToJson(const std::vector<RunResult>& runs, const QString& setupError);
bool resultsFromJson(const QByteArray& json, std::vector<RunResult>* runs, QString* setupError);

/** Runs `job` in this process; empty with `setupError` set when the agent cannot be loaded or configured. */
std::vector<RunResult> runJob(const WorkerJob& job, QString* setupError);

}  // namespace crawlerlab::grading

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The verdict of one test from its runs' results: each check compares what the agent believed at the end with
// what CrawlerLab's planner (sdk/planning.h, core's value iteration and policy evaluation) computes on the same
// world. A check passes when at least min_passing of its seeds pass (all, unless the test says otherwise).
#include <QString>
#include <vector>

#include "assignment.h"
#include "grading_run.h"

namespace crawlerlab::grading {

struct Verdict {
    bool passed = false;
    QString reason;     ///< why it failed (the first failing seed's reason), or what passed
    uint32_t seed = 0;  ///< the agent's seed of that failure
};

/** The runs a test asks the worker for: one per seed, two per seed for determinism. */
std::vector<RunRequest> runRequests(const GradingTest& test);

/** Judges `runs` (as runRequests() asked for them). */
Verdict judge(const GradingTest& test, const std::vector<RunResult>& runs);

}  // namespace crawlerlab::grading

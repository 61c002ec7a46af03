// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An assignment file (*.assignment.json, docs/grading.md): a teacher's tests of a student's agent, each on a
// world (a preset, a world file, or a random world from a seed the student never sees) with a check against
// CrawlerLab's own planner, points and limits. Teachers write these by hand, so a bad file gives one line naming
// the file, the test and the key, as the world loader does.
#include <QString>
#include <optional>
#include <vector>

#include "core/bellman.h"
#include "core/value_iteration.h"
#include "sdk/plugin/parameter.h"
#include "sdk/random_world.h"
#include "sdk/world.h"

namespace crawlerlab::grading {

enum class CheckKind {
    Values,       ///< V after the run against the planner's V
    Policy,       ///< the greedy policy's value under policy evaluation against the optimal value
    Determinism,  ///< two runs with the same seed take the same actions and end with the same tables
    Learning,     ///< the greedy path from the start after learning: optimal, or its return within bounds
    Cycle         ///< the greedy cycle's average reward after learning (the crawler's gait)
};

/** The check's name in a file: "values", "policy", "determinism", "learning", "cycle". */
QString checkName(CheckKind kind);

struct TestWorld {
    World world;
    QString text;                           ///< as the report names it: "preset:cliff", the file, the random spec
    QString cliWorld;                       ///< what `crawlerlab-cli learn` takes; empty for a random world
    std::optional<RandomWorldSpec> random;  ///< set for a random world
};

struct GradingTest {
    QString name;
    double points = 1;
    CheckKind check = CheckKind::Values;
    TestWorld world;
    std::optional<core::Value> gamma;  ///< the planner's discount, also given to the agent as its "gamma"
    ParameterSet parameters;           ///< the agent's parameters, as --set would give them (texts)
    long long steps = 0;               ///< steps to run before the check (0: the agent's tables after reset())
    long long episodes = 0;            ///< or episodes to run
    std::vector<uint32_t> seeds{1};    ///< one run per seed (determinism: two per seed)
    int minPassing = 0;                ///< seeds that must pass; 0 for all
    core::Value tolerance = 1e-3f;
    // values
    core::Backup backup = core::Backup::Optimal;  ///< Optimal or RandomPolicy
    core::SweepMode sweep = core::SweepMode::Synchronous;
    int plannerSweeps = 0;  ///< compare after this many sweeps from V = 0; 0 for the converged values
    // policy
    bool allTies = false;  ///< the policy lists exactly the optimal actions, not just some of them
    // learning
    bool optimalPath = false;
    std::optional<double> minReturn;
    std::optional<double> maxReturn;
    // cycle
    bool optimalCycle = false;
    std::optional<double> minAverageReward;
    // limits
    double timeLimit = 10;  ///< seconds for all of the test's runs
    int memoryLimitMb = 1024;
};

struct Assignment {
    QString file;
    QString name;
    QString description;
    std::vector<GradingTest> tests;

    double totalPoints() const;
};

/** Reads an assignment file (at most 16 MB, no key twice); world files are found relative to it. */
std::optional<Assignment> loadAssignment(const QString& path, QString* error);

/** The same from text: `source` names it in errors, `folder` is where relative world files are. */
std::optional<Assignment> parseAssignment(const QByteArray& json, const QString& source, const QString& folder,
                                          QString* error);

}  // namespace crawlerlab::grading

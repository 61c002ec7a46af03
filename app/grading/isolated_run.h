// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A student's agent runs in a child process: `crawlerlab-cli grade-worker JOB RESULT`, under a wall-clock limit,
// an address-space limit (RLIMIT_AS) and an output limit, in a process group of its own. A crash, a hang, an
// exception, a memory blow-up, a flood of output or a fork fail the test that ran it, with the reason; the grader
// goes on with the next test.
#include <QString>
#include <QStringList>
#include <vector>

#include "grading_run.h"

namespace crawlerlab::grading {

struct IsolationLimits {
    double seconds = 10;
    int memoryMb = 1024;
    qint64 outputBytes = 16 * 1024 * 1024;  ///< what the agent may write to stderr (stdout goes nowhere)
};

struct IsolatedOutcome {
    QString failure;  ///< the child did not deliver results: why (a crash, the time limit, a setup error)
    std::vector<RunResult> runs;
    double seconds = 0;
};

/** The program that runs a job: `program ARGUMENTS... grade-worker JOB RESULT` (the CLI itself, its --language). */
struct WorkerCommand {
    QString program;
    QStringList arguments;
};

/** Runs `job` in the worker within `limits`. */
IsolatedOutcome runIsolated(const WorkerCommand& worker, const WorkerJob& job, const IsolationLimits& limits);

/** The worker's side: reads the job file, runs it (runJob), writes the result file; the process exit code. */
int workerMain(const QString& jobFile, const QString& resultFile);

}  // namespace crawlerlab::grading

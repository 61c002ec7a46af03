// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A student's agent runs in a child process: `crawlerlab-cli grade-worker`, which reads the job on stdin and
// sends the results back on stdout, under a wall-clock limit, an address-space limit (RLIMIT_AS) and an output
// limit, in a session of its own (no controlling terminal) and an empty working folder, where Linux allows it in
// namespaces of its own (worker_namespace.h), and as one process (no_child_processes.h).
// A crash, a hang, an exception, a memory blow-up, a flood of output or a fork fail the test that ran it, with the
// reason; the grader goes on with the next test.
#include <QMap>
#include <QString>
#include <QStringList>
#include <vector>

#include "grading_run.h"

namespace crawlerlab::grading {

struct IsolationLimits {
    double seconds = 10;
    int memoryMb = 1024;
    qint64 outputBytes = 16 * 1024 * 1024;  ///< what the agent may write to stderr (stdout goes nowhere)
    QMap<QString, QString> environment;     ///< variables set for the worker beyond the grader's own
};

struct IsolatedOutcome {
    QString failure;  ///< the child did not deliver results: why (a crash, the time limit, a setup error)
    std::vector<RunResult> runs;
    double seconds = 0;
    bool agentLoaded = false;  ///< the worker got as far as loading the agent (its runtime started)
    bool timedOut = false;
    bool answered = false;  ///< the worker sent its results (perhaps only the agent's setup error)
};

/** The program that runs a job: `program ARGUMENTS... grade-worker` (the CLI itself, its --language). */
struct WorkerCommand {
    QString program;
    QStringList arguments;
};

/** Runs `job` in the worker within `limits`. */
IsolatedOutcome runIsolated(const WorkerCommand& worker, const WorkerJob& job, const IsolationLimits& limits);

/** The worker's side: reads the job from stdin, runs it (runJob), writes the results to stdout; the exit code. */
int workerMain();

}  // namespace crawlerlab::grading

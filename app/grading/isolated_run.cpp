// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "isolated_run.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <cstring>

#include "sdk/atomic_save.h"
#include "sdk/input_file.h"

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// The last lines the agent wrote to stderr (a traceback, faulthandler's report of a crash), at most `lines`.
QString stderrTail(const QString& path, int lines) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return QString();
    const qint64 size = f.size();
    f.seek(qMax<qint64>(0, size - 4096));
    QStringList all = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (all.size() > lines) all = all.mid(all.size() - lines);
    return all.join(QLatin1Char('\n'));
}

// AddressSanitizer reserves terabytes of address space for its shadow memory, so a sanitized worker cannot start
// under RLIMIT_AS: the sanitizer build (docs/sanitizers.md) grades without the memory limit.
#ifdef CRAWLERLAB_SANITIZED_BUILD
const bool kLimitAddressSpace = false;
#else
const bool kLimitAddressSpace = true;
#endif

// Ends the child's whole process group: the worker and anything the agent forked.
void killGroup(qint64 pid) {
    if (pid > 0) ::kill(-static_cast<pid_t>(pid), SIGKILL);
}

}  // namespace

IsolatedOutcome runIsolated(const WorkerCommand& worker, const WorkerJob& job, const IsolationLimits& limits) {
    IsolatedOutcome outcome;
    QTemporaryDir dir;
    if (!dir.isValid()) {
        outcome.failure = Text::tr("the grader could not make a temporary folder: %1").arg(dir.errorString());
        return outcome;
    }
    const QString jobFile = dir.filePath(QStringLiteral("job.json"));
    const QString resultFile = dir.filePath(QStringLiteral("result.json"));
    const QString errorFile = dir.filePath(QStringLiteral("stderr.txt"));
    {
        QFile f(jobFile);
        if (!f.open(QIODevice::WriteOnly) || f.write(jobToJson(job)) < 0) {
            outcome.failure = Text::tr("the grader could not write %1: %2").arg(jobFile, f.errorString());
            return outcome;
        }
    }

    QProcess process;
    process.setStandardInputFile(QProcess::nullDevice());
    process.setStandardOutputFile(QProcess::nullDevice());  // an agent's prints never reach the report
    process.setStandardErrorFile(errorFile);
    const rlim_t memory = static_cast<rlim_t>(limits.memoryMb) * 1024 * 1024;
    const rlim_t output = static_cast<rlim_t>(limits.outputBytes);
    const rlim_t cpu = static_cast<rlim_t>(limits.seconds) + 2;  // a backstop should the grader itself be stopped
    // Runs in the child between fork and exec: only async-signal-safe calls.
    process.setChildProcessModifier([memory, output, cpu] {
        ::setpgid(0, 0);
        const struct rlimit as = {memory, memory};
        const struct rlimit fsize = {output, output};
        const struct rlimit core = {0, 0};
        const struct rlimit seconds = {cpu, cpu};
        if (kLimitAddressSpace) ::setrlimit(RLIMIT_AS, &as);
        ::setrlimit(RLIMIT_FSIZE, &fsize);
        ::setrlimit(RLIMIT_CORE, &core);
        ::setrlimit(RLIMIT_CPU, &seconds);
    });
    QElapsedTimer clock;
    clock.start();
    process.start(worker.program, worker.arguments + QStringList{QStringLiteral("grade-worker"), jobFile, resultFile});
    if (!process.waitForStarted(10000)) {
        outcome.failure = Text::tr("the grader could not start %1: %2").arg(worker.program, process.errorString());
        return outcome;
    }
    const qint64 pid = process.processId();
    const bool finished = process.waitForFinished(static_cast<int>(limits.seconds * 1000));
    killGroup(pid);  // a hung worker, and whatever the agent forked and left behind
    if (!finished) process.waitForFinished(5000);
    outcome.seconds = clock.elapsed() / 1000.0;
    const QString tail = stderrTail(errorFile, 6);
    const QString detail = tail.isEmpty() ? QString() : QStringLiteral("\n") + tail;

    if (!finished) {
        outcome.failure = Text::tr("did not finish within the time limit of %1 s").arg(limits.seconds);
        return outcome;
    }
    if (process.exitStatus() == QProcess::CrashExit) {
        const int signal = process.exitCode();
        if (signal == SIGXFSZ)
            outcome.failure =
                Text::tr("the agent wrote more than %1 MB of output").arg(limits.outputBytes / (1024 * 1024));
        else if (signal == SIGXCPU)
            outcome.failure = Text::tr("used more than %1 s of processor time").arg(static_cast<long long>(cpu));
        else
            outcome.failure = Text::tr("the agent's process crashed (signal %1, %2)")
                                  .arg(signal)
                                  .arg(QString::fromLocal8Bit(::strsignal(signal))) +
                              detail;
        return outcome;
    }
    QString reason;
    const std::optional<QByteArray> bytes = readInputFile(resultFile, 256 * 1024 * 1024, &reason);
    QString setupError;
    if (!bytes || !resultsFromJson(*bytes, &outcome.runs, &setupError) || outcome.runs.size() != job.runs.size()) {
        outcome.runs.clear();
        if (!setupError.isEmpty())
            outcome.failure = setupError;
        else
            outcome.failure =
                Text::tr("the agent's process ended (exit code %1) before the test finished").arg(process.exitCode()) +
                detail;
        return outcome;
    }
    return outcome;
}

int workerMain(const QString& jobFile, const QString& resultFile) {
    QString reason;
    const std::optional<QByteArray> bytes = readInputFile(jobFile, 256 * 1024 * 1024, &reason);
    if (!bytes) return 3;
    std::optional<WorkerJob> job = jobFromJson(*bytes, &reason);
    if (!job) return 3;
    QString setupError;
    const std::vector<RunResult> runs = runJob(*job, &setupError);
    // Atomic: a worker killed while writing leaves no half result the grader could misread.
    return writeFileAtomically(resultFile, resultsToJson(runs, setupError), &reason) ? 0 : 3;
}

}  // namespace crawlerlab::grading

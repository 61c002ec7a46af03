// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "isolated_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <cerrno>
#include <cstring>
#include <optional>

#include "no_child_processes.h"
#include "worker_namespace.h"

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// The agent's stderr file, opened by the grader before the worker starts and read only through this descriptor:
// the agent can replace the file's name (with a FIFO, a link to /dev/zero), but not what the descriptor points at,
// a regular file that RLIMIT_FSIZE keeps small.
class CapturedStderr {
public:
    explicit CapturedStderr(const QString& path)
        : fd_(::open(QFile::encodeName(path).constData(), O_RDONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600)) {
    }
    ~CapturedStderr() {
        if (fd_ >= 0) ::close(fd_);
    }
    CapturedStderr(const CapturedStderr&) = delete;
    CapturedStderr& operator=(const CapturedStderr&) = delete;
    bool isOpen() const { return fd_ >= 0; }

    qint64 size() const {
        struct stat st {};
        return fd_ >= 0 && ::fstat(fd_, &st) == 0 ? static_cast<qint64>(st.st_size) : 0;
    }

    // The last lines the agent wrote (a traceback, faulthandler's report of a crash), at most `lines`, from the
    // last 4 KB.
    QString tail(int lines) const {
        if (fd_ < 0) return QString();
        char buffer[4096];
        const qint64 start = qMax<qint64>(0, size() - static_cast<qint64>(sizeof buffer));
        const ssize_t n = ::pread(fd_, buffer, sizeof buffer, static_cast<off_t>(start));
        if (n <= 0) return QString();
        QStringList all =
            QString::fromUtf8(buffer, static_cast<qsizetype>(n)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        if (all.size() > lines) all = all.mid(all.size() - lines);
        return all.join(QLatin1Char('\n'));
    }

private:
    int fd_;
};

// AddressSanitizer reserves terabytes of address space for its shadow memory, so a sanitized worker cannot start
// under RLIMIT_AS: the sanitizer build (docs/sanitizers.md) grades without the memory limit.
#ifdef CRAWLERLAB_SANITIZED_BUILD
const bool kLimitAddressSpace = false;
#else
const bool kLimitAddressSpace = true;
#endif

// More results than any world's tables need: a worker that sends more is flooding the grader.
const qsizetype kMaxResultBytes = 64 * 1024 * 1024;

const char kLoadedMark = 'L';

// Ends the child's whole process group: the worker and anything the agent forked.
void killGroup(qint64 pid) {
    if (pid > 0) ::kill(-static_cast<pid_t>(pid), SIGKILL);
}

}  // namespace

IsolatedOutcome runIsolated(const WorkerCommand& worker, const WorkerJob& job, const IsolationLimits& limits) {
    // The agent keeps the grader's user id and sees the host's /proc: were the grader dumpable, the agent could
    // write into its memory through /proc/<pid>/mem. A process that is not dumpable can be traced only with
    // CAP_SYS_PTRACE in the user namespace it started in, which the agent, in a namespace of its own, lacks.
    ::prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);
    IsolatedOutcome outcome;
    QTemporaryDir dir;
    if (!dir.isValid()) {
        outcome.failure = Text::tr("the grader could not make a temporary folder: %1").arg(dir.errorString());
        return outcome;
    }
    const QString errorFile = dir.filePath(QStringLiteral("stderr.txt"));
    const CapturedStderr captured(errorFile);
    if (!captured.isOpen()) {
        outcome.failure = Text::tr("the grader could not make a temporary folder: %1")
                              .arg(QString::fromLocal8Bit(std::strerror(errno)));
        return outcome;
    }

    // The job goes in over stdin and the results come back over stdout: no file the agent could find by its name
    // holds the job (the hidden world) or could be forged as the results.
    QProcess process;
    process.setStandardErrorFile(errorFile);
    const rlim_t memory = static_cast<rlim_t>(limits.memoryMb) * 1024 * 1024;
    const rlim_t output = static_cast<rlim_t>(limits.outputBytes);
    const rlim_t cpu = static_cast<rlim_t>(limits.seconds) + 2;  // a backstop should the grader itself be stopped
    // Runs in the child between fork and exec: only async-signal-safe calls.
    // The worker starts in an empty folder of its own: a relative path of the grader's (its outputs, its
    // assignment) names nothing there.
    const QString home = dir.filePath(QStringLiteral("cwd"));
    if (!QDir().mkdir(home)) {
        outcome.failure = Text::tr("the grader could not make a temporary folder: %1").arg(home);
        return outcome;
    }
    process.setWorkingDirectory(home);
    // Nor does the shell's record of the folder it was in name the grader's.
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("PWD"), home);
    environment.remove(QStringLiteral("OLDPWD"));
    for (auto it = limits.environment.cbegin(); it != limits.environment.cend(); ++it)
        environment.insert(it.key(), it.value());
    process.setProcessEnvironment(environment);
    process.setChildProcessModifier([memory, output, cpu] {
        // A session of its own, and so no controlling terminal: the grader's terminal (/dev/tty) cannot be
        // opened, so the agent can neither type into the teacher's shell (TIOCSTI), nor stop or interrupt the
        // grader with a ^Z or ^C there, nor print a forged report on it. The session is also the process group
        // that killGroup() ends.
        if (::setsid() < 0) ::setpgid(0, 0);
        const struct rlimit as = {memory, memory};
        const struct rlimit fsize = {output, output};
        const struct rlimit core = {0, 0};
        const struct rlimit seconds = {cpu, cpu};
        if (kLimitAddressSpace) ::setrlimit(RLIMIT_AS, &as);
        ::setrlimit(RLIMIT_FSIZE, &fsize);
        ::setrlimit(RLIMIT_CORE, &core);
        ::setrlimit(RLIMIT_CPU, &seconds);
        // Whatever the grader was started with (a log, a socket, a terminal) stays out of the worker: every
        // descriptor above the standard streams closes on exec. Qt's own are closed on exec already.
        struct rlimit files {};
        const int highest = ::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < 65536
                                ? static_cast<int>(files.rlim_cur)
                                : 65536;
        for (int fd = 3; fd < highest; ++fd) {
            const int flags = ::fcntl(fd, F_GETFD);
            if (flags >= 0 && !(flags & FD_CLOEXEC)) ::fcntl(fd, F_SETFD, flags | FD_CLOEXEC);
        }
    });
    QElapsedTimer clock;
    clock.start();
    process.start(worker.program, worker.arguments + QStringList{QStringLiteral("grade-worker")});
    if (!process.waitForStarted(10000)) {
        outcome.failure = Text::tr("the grader could not start %1: %2").arg(worker.program, process.errorString());
        return outcome;
    }
    const qint64 pid = process.processId();
    process.write(jobToJson(job));
    process.closeWriteChannel();
    // Waits in slices, taking the results as they come, so that a worker that floods stdout is stopped at
    // kMaxResultBytes rather than filling the grader's memory.
    QByteArray results;
    bool finished = false, flooded = false;
    const qint64 limit = static_cast<qint64>(limits.seconds * 1000);
    while (!finished && !flooded && clock.elapsed() < limit) {
        finished = process.waitForFinished(static_cast<int>(qMin<qint64>(100, limit - clock.elapsed())));
        results += process.readAllStandardOutput();
        flooded = results.size() > kMaxResultBytes;
        if (!finished && process.state() == QProcess::NotRunning) finished = true;
    }
    killGroup(pid);  // a hung worker, and whatever the agent forked and left behind
    if (!finished) process.waitForFinished(5000);
    outcome.seconds = clock.elapsed() / 1000.0;
    const QString tail = captured.tail(6);
    const QString detail = tail.isEmpty() ? QString() : QStringLiteral("\n") + tail;

    // The worker announces the loaded agent with one byte before the results (a JSON object).
    outcome.agentLoaded = results.startsWith(kLoadedMark);
    if (outcome.agentLoaded) results.remove(0, 1);
    // One write larger than RLIMIT_FSIZE is cut short without SIGXFSZ (that comes with the next write): a stderr
    // file at the limit is a flood too.
    if (captured.size() >= limits.outputBytes) {
        outcome.failure = Text::tr("the agent wrote more than %1 MB of output").arg(limits.outputBytes / (1024 * 1024));
        return outcome;
    }
    if (flooded) {
        outcome.failure = Text::tr("the agent's process sent more than %1 MB of results").arg(kMaxResultBytes >> 20);
        return outcome;
    }
    if (!finished) {
        outcome.timedOut = true;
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
    QString setupError;
    outcome.answered = process.exitCode() == 0 && resultsFromJson(results, &outcome.runs, &setupError);
    if (!outcome.answered || outcome.runs.size() != job.runs.size()) {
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

namespace {

// Reads all of `fd` (at most `limit` bytes); nullopt on an error or a longer input.
std::optional<QByteArray> readAll(int fd, qint64 limit) {
    QByteArray bytes;
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return std::nullopt;
        if (n == 0) return bytes;
        bytes.append(buffer, static_cast<qsizetype>(n));
        if (bytes.size() > limit) return std::nullopt;
    }
}

bool writeAll(int fd, const QByteArray& bytes) {
    qsizetype done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += n;
    }
    return true;
}

}  // namespace

int workerMain() {
    // exec made the worker dumpable again; the agent must not write into it (or its init) either, and both
    // inherit the flag when they are forked (see runIsolated).
    ::prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);
    const std::optional<QByteArray> bytes = readAll(STDIN_FILENO, 256 * 1024 * 1024);
    // The agent gets neither the job nor the results channel as a standard stream: stdin and stdout become
    // /dev/null, and the results leave through a copy of stdout that is closed on exec.
    const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
    const int results = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
    if (null < 0 || results < 0 || ::dup2(null, STDIN_FILENO) < 0 || ::dup2(null, STDOUT_FILENO) < 0) return 3;
    ::close(null);
    if (!bytes) return 3;
    QString reason;
    std::optional<WorkerJob> job = jobFromJson(*bytes, &reason);
    if (!job) return 3;
    // Without the namespaces (the grader warned once) the agent runs in this process as before.
    enterAgentNamespace(&reason);
    // The agent runs as one process, which the memory limit covers whole (no_child_processes.h); a kernel
    // without seccomp grades as before.
    forbidChildProcesses(&reason);
    QString setupError;
    const std::vector<RunResult> runs =
        runJob(*job, &setupError, [results] { writeAll(results, QByteArray(1, kLoadedMark)); });
    return writeAll(results, resultsToJson(runs, setupError)) ? 0 : 3;
}

}  // namespace crawlerlab::grading

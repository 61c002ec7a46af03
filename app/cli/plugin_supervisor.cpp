// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "plugin_supervisor.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sdk/plugin/plugin_call_board.h"
#include "sdk/runner/stepper.h"
#include "terminal_text.h"

namespace crawlerlab::cli {

using plugin_calls::Board;
using plugin_calls::Callee;
using plugin_calls::Phase;
using plugin_calls::ThreadRecord;

namespace {
pid_t watchedChild = 0;
volatile sig_atomic_t stopAsked = 0;  // a signal that asks the command to end reached this process

// A signal someone sent to this process (kill, timeout(1)) goes on to the command. One the terminal sends (Ctrl-C,
// a hang-up) reaches the child by itself, as a member of the same process group: it is not sent twice.
void passSignalOn(int signal, siginfo_t* info, void*) {
    stopAsked = signal;
    if (watchedChild > 0 && (info->si_code == SI_USER || info->si_code == SI_QUEUE)) kill(watchedChild, signal);
}

constexpr int kPassedSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr int kInterruptedExitCode = 128 + SIGINT;  // what a command that handles Ctrl-C exits with

void passSignalsOnToTheChild() {
    struct sigaction action = {};
    action.sa_sigaction = passSignalOn;
    action.sa_flags = SA_SIGINFO | SA_RESTART;
    sigemptyset(&action.sa_mask);
    for (int signal : kPassedSignals) {
        // An ignored signal stays ignored (nohup, a background job's SIGINT): the child ignores it too.
        struct sigaction before = {};
        if (sigaction(signal, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
        sigaction(signal, &action, nullptr);
    }
}

// Whether a signal that ended the child came from outside (Ctrl-C, kill, a closed pipe): the command's own way to
// end, never a plugin's fault. A plugin that raises one on itself, or writes to a socket of its own that closed,
// ends the child with it while this process got no such signal and standard output still has its reader.
bool endsFromOutside(int signal) {
    if (signal == SIGPIPE) {
        pollfd out = {STDOUT_FILENO, 0, 0};
        return poll(&out, 1, 0) == 1 && (out.revents & (POLLERR | POLLHUP));
    }
    for (int s : kPassedSignals)
        if (s == signal) return stopAsked == signal;
    return false;
}

QString textOf(const char* chars, std::size_t size) {
    return QString::fromUtf8(chars, int(strnlen(chars, size)));
}

// "the run stopped: step 5: " and `what` about the call: %1 the plugin ("the agent faulty"), %2 the function, %3
// `detail`; for a plugin being loaded, `what` and " while it was loaded".
QString messageAbout(const ThreadRecord& record, const QString& what, const QString& detail) {
    const auto callee = Callee(record.callee.load(std::memory_order_relaxed));
    const auto phase = Phase(record.phase.load(std::memory_order_relaxed));
    // A plugin file's path or an experiment's plugin id can hold a line break: the message stays one line.
    const QString who = Stepper::pluginName(callee, displayText(textOf(record.name, sizeof record.name)));
    const QString function = textOf(record.function, sizeof record.function);
    const QString done = what.arg(who, function, detail);
    if (phase == Phase::Loading)
        return QCoreApplication::translate("CrawlerLabCli", "%1 while it was loaded").arg(done);
    const QString stopped = QCoreApplication::translate("CrawlerLabCli", "the run stopped: %1: %2")
                                .arg(Stepper::whereText(phase, record.step.load(std::memory_order_relaxed)), done);
    // An experiment's run, named as the experiment names one that stopped, so that it can be run again alone.
    const QString run = textOf(record.run, sizeof record.run);
    if (run.isEmpty()) return stopped;
    return QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(displayText(run), stopped);
}

QString signalName(int signal) {
    const char* abbreviation = sigabbrev_np(signal);
    return abbreviation ? QStringLiteral("SIG%1").arg(QLatin1String(abbreviation)) : QString();
}

// The record of the thread that took the crash signal, or else of a thread inside a plugin call; null for none.
const ThreadRecord* culprit(const Board& board, int crashSignal) {
    const int used = std::min(board.threadsUsed.load(std::memory_order_acquire), Board::kThreads);
    for (int i = 0; i < used; ++i)
        if (crashSignal && board.threads[i].crashSignal.load(std::memory_order_relaxed) == crashSignal)
            return &board.threads[i];
    for (int i = 0; i < used; ++i)
        if (board.threads[i].inCall.load(std::memory_order_acquire)) return &board.threads[i];
    return nullptr;
}

// The call under way, else the one with the most steps behind it (the latest of a run's threads): what the child
// did last, for a crash outside any call. Null when no plugin was ever called.
const ThreadRecord* lastCall(const Board& board) {
    const int used = std::min(board.threadsUsed.load(std::memory_order_acquire), Board::kThreads);
    const ThreadRecord* last = nullptr;
    for (int i = 0; i < used; ++i) {
        const ThreadRecord& record = board.threads[i];
        if (record.inCall.load(std::memory_order_acquire)) return &record;
        if (record.function[0] &&
            (!last || record.step.load(std::memory_order_relaxed) >= last->step.load(std::memory_order_relaxed)))
            last = &record;
    }
    return last;
}

// Watches the plugin calls while the child runs: a call whose sequence number has not moved for `limit` is frozen.
class FreezeWatch {
public:
    explicit FreezeWatch(std::chrono::seconds limit) : limit_(limit) {}

    /** The record whose call has stood still past the limit, or null. `elapsed` is the time since the last look. */
    const ThreadRecord* look(const Board& board, std::chrono::milliseconds elapsed) {
        // A stopped process group (Ctrl-Z) stops this watch too: a long pause counts as one look's time at most.
        elapsed = std::min(elapsed, std::chrono::milliseconds(1000));
        const int used = std::min(board.threadsUsed.load(std::memory_order_acquire), Board::kThreads);
        for (int i = 0; i < used; ++i) {
            const ThreadRecord& record = board.threads[i];
            const std::uint32_t sequence = record.sequence.load(std::memory_order_relaxed);
            if (!record.inCall.load(std::memory_order_acquire) || sequence != sequence_[i]) {
                sequence_[i] = sequence;
                still_[i] = std::chrono::milliseconds(0);
                continue;
            }
            still_[i] += elapsed;
            if (still_[i] >= limit_) return &record;
        }
        return nullptr;
    }

private:
    std::chrono::milliseconds limit_;
    std::uint32_t sequence_[Board::kThreads] = {};
    std::chrono::milliseconds still_[Board::kThreads] = {};
};

// Ends this process as the child was ended, so that the shell sees the same (130 for Ctrl-C, 141 for a closed pipe).
int endLikeTheChild(int signal) {
    struct sigaction fallback = {};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    sigaction(signal, &fallback, nullptr);
    sigset_t just;
    sigemptyset(&just);
    sigaddset(&just, signal);
    sigprocmask(SIG_UNBLOCK, &just, nullptr);
    raise(signal);
    return 128 + signal;
}

// Processes a plugin started and left behind (a forked helper, a daemon) end with the command: this process is
// their reaper (PR_SET_CHILD_SUBREAPER), so once the child is gone they are its children, found in /proc.
void endLeftoverProcesses() {
    const pid_t self = getpid();
    for (int round = 0; round < 50; ++round) {
        int found = 0;
        QDir proc(QStringLiteral("/proc"));
        for (const QString& entry : proc.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            bool isPid = false;
            const pid_t pid = entry.toInt(&isPid);
            if (!isPid) continue;
            QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
            if (!stat.open(QIODevice::ReadOnly)) continue;
            // "pid (name) state ppid ...": the name may hold spaces and parentheses, so read after the last ')'.
            const QByteArray line = stat.readAll();
            const QList<QByteArray> fields = line.mid(line.lastIndexOf(')') + 2).split(' ');
            if (fields.size() > 1 && fields[1].toInt() == self) {
                kill(pid, SIGKILL);
                ++found;
            }
        }
        while (waitpid(-1, nullptr, WNOHANG) > 0) {
        }
        if (found == 0) return;
        usleep(10 * 1000);
    }
}

// When the first signal asking to end arrived (the first time this is asked after it).
std::chrono::steady_clock::time_point askedAt() {
    static std::chrono::steady_clock::time_point first;
    static bool seen = false;
    if (!seen) {
        seen = true;
        first = std::chrono::steady_clock::now();
    }
    return first;
}

// Waits for the child, looking at the board four times a second. Returns the frozen call's record (the child is
// then killed) or null, with the child's wait status in `status`.
const ThreadRecord* waitForTheChild(pid_t child, const Board& board, int* status) {
    FreezeWatch watch{std::chrono::seconds(pluginCallTimeoutSeconds())};
    const int pidfd = int(syscall(SYS_pidfd_open, child, 0));
    auto last = std::chrono::steady_clock::now();
    for (;;) {
        if (pidfd >= 0) {
            pollfd ready = {pidfd, POLLIN, 0};
            poll(&ready, 1, 250);
        } else {
            usleep(20 * 1000);  // an old kernel: a short nap, so that a quick command does not wait for a long one
        }
        const pid_t ended = waitpid(child, status, WNOHANG);
        if (ended == child || (ended < 0 && errno != EINTR)) break;
        // A command asked to end gets a few seconds to clean up; a plugin that ignores the signal does not keep
        // Ctrl-C from working (it is killed then, and this process ends by the signal).
        if (stopAsked && std::chrono::steady_clock::now() - askedAt() > std::chrono::seconds(3)) {
            kill(child, SIGKILL);
            while (waitpid(child, status, 0) < 0 && errno == EINTR) {
            }
            if (pidfd >= 0) close(pidfd);
            endLeftoverProcesses();
            endLikeTheChild(stopAsked);
        }
        const auto now = std::chrono::steady_clock::now();
        const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(now - last);
        if (elapsed < std::chrono::milliseconds(250)) continue;
        last = now;
        if (const ThreadRecord* frozen = watch.look(board, elapsed)) {
            kill(child, SIGKILL);
            while (waitpid(child, status, 0) < 0 && errno == EINTR) {
            }
            if (pidfd >= 0) close(pidfd);
            return frozen;
        }
    }
    if (pidfd >= 0) close(pidfd);
    return nullptr;
}

}  // namespace

int pluginCallTimeoutSeconds() {
    // A whole number of seconds from 1 to a day, written as one (no sign, spaces or leading zeros); anything else
    // is the default here, and a usage error of the command (pluginCallTimeoutIsMistyped).
    const QByteArray given = qgetenv("CRAWLERLAB_PLUGIN_TIMEOUT");
    static const QRegularExpression wholeNumber(QStringLiteral("^[1-9][0-9]{0,4}$"));
    const int seconds = wholeNumber.match(QString::fromLatin1(given)).hasMatch() ? given.toInt() : 0;
    return seconds >= 1 && seconds <= 86400 ? seconds : 300;
}

bool pluginCallTimeoutIsMistyped() {
    return qEnvironmentVariableIsSet("CRAWLERLAB_PLUGIN_TIMEOUT") &&
           QByteArray::number(pluginCallTimeoutSeconds()) != qgetenv("CRAWLERLAB_PLUGIN_TIMEOUT");
}

int runWatchingPlugins(int argc, char** argv, int (*command)(int, char**), void (*prepareMessages)(int, char**),
                       void (*report)(const QString&)) {
    Board* board = plugin_calls::shareBoardWithChildren();
    if (!board) return command(argc, argv);
    const pid_t parent = getpid();
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    const pid_t child = fork();
    if (child < 0) return command(argc, argv);
    if (child == 0) {
        // The command must not outlive the process the shell waits for (kill -9 of it).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(1);
        plugin_calls::markCrashesOnTheBoard();
        const int status = command(argc, argv);
        board->commandFinished.store(1, std::memory_order_release);
#ifndef CRAWLERLAB_SANITIZED_BUILD
        // Done: the plugins' static destructors and atexit handlers are not run, so that one crashing, hanging or
        // exiting with another code cannot turn a finished command into a failure (every output is written). The
        // sanitizer build exits as usual: its leak check runs at exit, and its verdict must reach the tests.
        std::fflush(nullptr);
        _exit(status);
#endif
        return status;
    }
    watchedChild = child;
    passSignalsOnToTheChild();
    int status = 0;
    const ThreadRecord* frozen = waitForTheChild(child, *board, &status);
    endLeftoverProcesses();
    const bool finished = board->commandFinished.load(std::memory_order_acquire);
    QString message;
    if (frozen) {
        prepareMessages(argc, argv);
        message =
            messageAbout(*frozen,
                         QCoreApplication::translate(
                             "CrawlerLabCli", "%1 did not return from %2() within %3 s (CRAWLERLAB_PLUGIN_TIMEOUT)"),
                         QString::number(pluginCallTimeoutSeconds()));
    } else if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        if (endsFromOutside(signal)) return endLikeTheChild(signal);
        // A real-time signal (34 and up) has no abbreviation: its number alone, not "signal 34, ".
        const QString name = signalName(signal);
        const QString taken = name.isEmpty() ? QString::number(signal) : QStringLiteral("%1, %2").arg(signal).arg(name);
        // A thread outside every call took it: a thread a plugin started (also one that crashes after its call
        // returned), or the signal a plugin sent its process (Python's os.kill). The call under way is not to
        // blame, but what ran last is the lead the student needs.
        // A signal that kills without a handler of ours (SIGXFSZ, SIGUSR2, …) records nothing: it is outside a
        // call unless a thread is in one.
        const ThreadRecord* record =
            board->crashOutsideACall.load(std::memory_order_relaxed) == signal ? nullptr : culprit(*board, signal);
        if (record) {
            prepareMessages(argc, argv);
            message = messageAbout(
                *record, QCoreApplication::translate("CrawlerLabCli", "%1 crashed in %2() (signal %3)"), taken);
        } else {
            // SIGKILL outside a call is the system's (the out-of-memory killer) or a user's, never a plugin's crash.
            const ThreadRecord* last = finished || signal == SIGKILL ? nullptr : lastCall(*board);
            if (!last) return endLikeTheChild(signal);
            prepareMessages(argc, argv);
            message = messageAbout(*last,
                                   QCoreApplication::translate("CrawlerLabCli",
                                                               "the process crashed (signal %3) outside a plugin "
                                                               "call; the last call was %2() of %1"),
                                   taken);
        }
    } else if (finished && WIFEXITED(status) && WEXITSTATUS(status) == kInterruptedExitCode && stopAsked != SIGINT) {
        // The command's answer to Ctrl-C (an interrupted experiment writes the runs that finished), but no SIGINT
        // reached this process: a plugin raised it on its own process.
        const ThreadRecord* last = lastCall(*board);
        if (!last) return kInterruptedExitCode;
        prepareMessages(argc, argv);
        message = messageAbout(*last,
                               QCoreApplication::translate("CrawlerLabCli",
                                                           "a plugin interrupted the command (signal %3) although "
                                                           "no one pressed Ctrl-C; the last call was %2() of %1"),
                               QStringLiteral("2, SIGINT"));
    } else if (finished) {
        return WEXITSTATUS(status);
    } else if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        const ThreadRecord* record = culprit(*board, 0);
        // The command's own early ends (a signal handler's exit code 130) pass; an exit inside a plugin call, or a
        // success that the command never reached, does not.
        if (!record && code != 0) return code;
        prepareMessages(argc, argv);
        message = record ? messageAbout(*record,
                                        QCoreApplication::translate("CrawlerLabCli",
                                                                    "%1 ended the process in %2() (exit code %3)"),
                                        QString::number(code))
                         : QCoreApplication::translate("CrawlerLabCli",
                                                       "the command ended before it finished (exit code 0): a "
                                                       "plugin called exit()");
    }
    report(message);
    return 1;
}

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Which plugin call each thread is in, kept where a supervising process can read it. A plugin runs in the
// program's own process, so an exception can be caught but a segmentation fault, an abort, an exit() or an endless
// loop inside it cannot: they end or freeze the process before any message. crawlerlab-cli therefore runs its
// command in a child process (docs/cli.md) over a board shared with it: the Stepper and the plugin registry mark
// every call into a plugin here, and when the child dies or a call stands still, the parent reads from the board
// which plugin, which function and which step it was, and says so.
//
// Without a shared board (the workbench, the tests, the benchmarks) every mark is one test of a null pointer.
// Each record is written only by its own thread, and read by the other process only after the child ended or while
// a call has not moved for seconds: relaxed atomics, no locks.
#include <QByteArray>
#include <QString>
#include <atomic>
#include <cstdint>

#include "sdk/sdk_export.h"

namespace crawlerlab::plugin_calls {

/** Whose function is called. */
enum class Callee : std::uint8_t {
    Agent,
    Environment,
    PluginFile,  ///< a plugin being loaded: its static constructors, id(), parameters(), create()
};

/** Where the run is, as the messages say it: "after step 4" (in step 5 or after it), "at the start", "before the first
 * step". */
enum class Phase : std::uint8_t { Start, InStep, AfterStep, BeforeFirstStep, Loading };

/** One thread's record on the board. */
struct ThreadRecord {
    std::atomic<std::uint32_t> sequence{0};  ///< one more at every call entered: a call that stands still keeps it
    std::atomic<std::uint8_t> inCall{0};     ///< 1 from a call's start to its return
    std::atomic<std::uint8_t> callee{0};
    std::atomic<std::uint8_t> phase{0};
    std::atomic<std::int32_t> crashSignal{0};  ///< the signal this thread took inside a call, set by the crash mark
    std::atomic<std::int64_t> step{0};         ///< the steps done (what a step counter shows)
    char function[32] = {};                    ///< the called function's name, e.g. "act"
    char name[192] = {};                       ///< the plugin's id (or file), UTF-8
    char run[96] = {};                         ///< which of several runs (an experiment's "0.5, seed 3"), or empty
    std::uint64_t nameOf = 0;                  ///< whose name is in `name` (CallMarks' names number): copied on change
};

/** The shared page: one record per thread that called a plugin. */
struct Board {
    static constexpr int kThreads = 64;
    std::atomic<int> threadsUsed{0};
    std::atomic<std::uint8_t> commandFinished{0};  ///< set when the command returned: a later exit is no plugin's
    /// The crash signal a thread took outside any plugin call (a thread a plugin started, a signal sent to the
    /// process that another thread took): then no call is to blame, and the supervisor says so.
    std::atomic<std::int32_t> crashOutsideACall{0};
    ThreadRecord threads[kThreads];
};

/**
 * Makes a board that processes forked after this call share (crawlerlab-cli's supervisor calls it before it forks,
 * before any thread starts). Returns null when the system refuses the shared page; nothing is marked then.
 */
CRAWLERLAB_SDK_EXPORT Board* shareBoardWithChildren();

/** The shared board, or null. */
CRAWLERLAB_SDK_EXPORT Board* sharedBoard();

/**
 * In the child: a crash signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) that a thread takes inside a plugin call
 * is written into its record before the process dies of it; outside a call the handler that was there before
 * (a sanitizer's report) handles it as before.
 */
CRAWLERLAB_SDK_EXPORT void markCrashesOnTheBoard();

/**
 * The call a runner's thread is in, for a window in the same process: it cannot freeze with the plugin (its own
 * thread reads this), and tells a call that stands still (an endless loop in a student's act()) from a slow run.
 * Written by the calling thread only; relaxed atomics, as on the board.
 */
struct LiveCall {
    std::atomic<std::uint32_t> sequence{0};  ///< one more at every call entered
    std::atomic<bool> inCall{false};
    std::atomic<bool> agent{true};          ///< the agent's function, or the environment's
    std::atomic<const char*> function{""};  ///< a string literal: "act", "step", ...
    std::atomic<long long> step{0};         ///< the steps done (what a step counter shows)
};

/**
 * The marks one caller (a Stepper, the registry loading a file) makes. `enter` before each call into a plugin,
 * `leave` when the calls of one step or one task are over; both cost a test of a null pointer without a board.
 */
class CRAWLERLAB_SDK_EXPORT CallMarks {
public:
    /**
     * The ids the records name, and which run of several it is (empty for a command's only run); they are copied
     * into a thread's record only when another caller wrote there.
     */
    void setNames(const QString& agent, const QString& environment, const QString& run = QString());
    void enter(Callee callee, const char* function, Phase phase, long long step);
    void leave();
    /** Marks every call in `live` too (null: no more); it must outlive the marks' use. */
    void showIn(LiveCall* live) { live_ = live; }

private:
    LiveCall* live_ = nullptr;
    QByteArray agent_;
    QByteArray environment_;
    QByteArray run_;
    std::uint64_t namesNumber_ = 0;  ///< unique to these names in this process: odd for the agent's, even the other
};

/** A scope that leaves when it ends, however it ends (a return, an exception). */
class LeaveAtEnd {
public:
    explicit LeaveAtEnd(CallMarks& marks) : marks_(marks) {}
    ~LeaveAtEnd() { marks_.leave(); }
    LeaveAtEnd(const LeaveAtEnd&) = delete;
    LeaveAtEnd& operator=(const LeaveAtEnd&) = delete;

private:
    CallMarks& marks_;
};

}  // namespace crawlerlab::plugin_calls

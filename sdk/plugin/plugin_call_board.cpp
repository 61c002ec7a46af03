// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/plugin_call_board.h"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <new>

#if defined(__unix__)
#include <sys/mman.h>
#endif

namespace crawlerlab::plugin_calls {

namespace {
Board* board = nullptr;

// This thread's record: taken at its first call into a plugin, null when there is no board or every record is
// taken (64 threads: an experiment's pool has one per core).
ThreadRecord* threadRecord() {
    thread_local ThreadRecord* record = nullptr;
    thread_local bool looked = false;
    if (!looked && board) {
        looked = true;
        const int index = board->threadsUsed.fetch_add(1, std::memory_order_relaxed);
        if (index < Board::kThreads) record = &board->threads[index];
    }
    return record;
}

void copyText(char* to, std::size_t size, const char* from, std::size_t length) {
    const std::size_t n = std::min(length, size - 1);
    std::memcpy(to, from, n);
    to[n] = '\0';
}

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
struct sigaction previousActions[sizeof kCrashSignals / sizeof kCrashSignals[0]];

// Async-signal-safe: atomic stores and sigaction only. The process then dies of the signal as it would have, so
// the supervisor sees which signal it was.
void crashHandler(int signal, siginfo_t* info, void* context) {
    int slot = 0;
    while (kCrashSignals[slot] != signal) ++slot;
    ThreadRecord* record = board ? threadRecord() : nullptr;
    if (record && record->inCall.load(std::memory_order_relaxed)) {
        record->crashSignal.store(signal, std::memory_order_relaxed);
        struct sigaction fallback = {};
        fallback.sa_handler = SIG_DFL;
        sigemptyset(&fallback.sa_mask);
        sigaction(signal, &fallback, nullptr);
        raise(signal);
        return;
    }
    if (board) board->crashOutsideACall.store(signal, std::memory_order_relaxed);
    const struct sigaction& before = previousActions[slot];
    if (before.sa_flags & SA_SIGINFO) {
        before.sa_sigaction(signal, info, context);
    } else if (before.sa_handler != SIG_IGN && before.sa_handler != SIG_DFL) {
        before.sa_handler(signal);
    } else {
        sigaction(signal, &before, nullptr);
        raise(signal);
    }
}
}  // namespace

Board* shareBoardWithChildren() {
#if defined(__unix__)
    if (board) return board;
    void* page = mmap(nullptr, sizeof(Board), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (page == MAP_FAILED) return nullptr;
    board = new (page) Board();
#endif
    return board;
}

Board* sharedBoard() {
    return board;
}

void markCrashesOnTheBoard() {
    for (std::size_t i = 0; i < sizeof kCrashSignals / sizeof kCrashSignals[0]; ++i) {
        struct sigaction action = {};
        action.sa_sigaction = crashHandler;
        action.sa_flags = SA_SIGINFO | SA_ONSTACK;
        sigemptyset(&action.sa_mask);
        sigaction(kCrashSignals[i], &action, &previousActions[i]);
    }
}

void CallMarks::setNames(const QString& agent, const QString& environment, const QString& run) {
    static std::atomic<std::uint64_t> namesGiven{0};
    agent_ = agent.toUtf8();
    environment_ = environment.toUtf8();
    run_ = run.toUtf8();
    namesNumber_ = 2 * (namesGiven.fetch_add(1, std::memory_order_relaxed) + 1);
}

void CallMarks::enter(Callee callee, const char* function, Phase phase, long long step) {
    if (live_) {
        live_->agent.store(callee != Callee::Environment, std::memory_order_relaxed);
        live_->function.store(function, std::memory_order_relaxed);
        live_->step.store(step, std::memory_order_relaxed);
        live_->sequence.store(live_->sequence.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        live_->inCall.store(true, std::memory_order_release);
    }
    if (!board) return;
    ThreadRecord* record = threadRecord();
    if (!record) return;
    const bool environment = callee == Callee::Environment;
    const QByteArray& name = environment ? environment_ : agent_;
    const std::uint64_t nameOf = namesNumber_ + (environment ? 0 : 1);
    if (record->nameOf != nameOf) {
        copyText(record->name, sizeof record->name, name.constData(), std::size_t(name.size()));
        copyText(record->run, sizeof record->run, run_.constData(), std::size_t(run_.size()));
        record->nameOf = nameOf;
    }
    copyText(record->function, sizeof record->function, function, std::strlen(function));
    record->callee.store(std::uint8_t(callee), std::memory_order_relaxed);
    record->phase.store(std::uint8_t(phase), std::memory_order_relaxed);
    record->step.store(step, std::memory_order_relaxed);
    record->sequence.store(record->sequence.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    record->inCall.store(1, std::memory_order_release);
}

void CallMarks::leave() {
    if (live_) live_->inCall.store(false, std::memory_order_release);
    if (!board) return;
    if (ThreadRecord* record = threadRecord()) record->inCall.store(0, std::memory_order_release);
}

}  // namespace crawlerlab::plugin_calls

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "call_watch.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "python_interpreter.h"

namespace crawlerlab::python {

using Clock = std::chrono::steady_clock;

struct CallWatch::State {
    double limitSeconds = 10;
    std::atomic<uint64_t> serial{0};  ///< odd while a call runs; each begin() and end() adds one
    std::atomic<unsigned long> thread{0};
    std::atomic<bool> fired{false};
    // The watchdog's own view, touched only on its thread.
    uint64_t seenSerial = 0;
    Clock::time_point seenSince;
};

namespace {

const auto kPollInterval = std::chrono::milliseconds(100);

// CallTimeLimitExceeded derives from BaseException, like KeyboardInterrupt, so that a student's
// `except Exception:` inside the loop does not swallow it. Made once, with the GIL held; never freed.
PyObject* timeLimitType() {
    static PyObject* type = PyErr_NewExceptionWithDoc(
        "crawlerlab.CallTimeLimitExceeded",
        "Raised in an agent's method that ran longer than its time limit (the python plugin's time_limit).",
        PyExc_BaseException, nullptr);
    return type;
}

// The one watchdog; leaked on purpose, so that its detached thread never outlives it.
class Watchdog {
public:
    static Watchdog& instance() {
        static Watchdog* watchdog = new Watchdog;
        return *watchdog;
    }

    void add(const std::shared_ptr<CallWatch::State>& state) {
        const std::lock_guard<std::mutex> lock(mutex_);
        watches_.push_back(state);
        if (!running_) {
            running_ = true;
            std::thread([this] { loop(); }).detach();
        }
    }

    void remove(const CallWatch::State* state) {
        const std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = watches_.begin(); it != watches_.end(); ++it)
            if (it->get() == state) {
                watches_.erase(it);
                break;
            }
        wake_.notify_all();
    }

private:
    void loop() {
        for (;;) {
            std::vector<std::shared_ptr<CallWatch::State>> overdue;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait_for(lock, kPollInterval);
                if (watches_.empty()) {
                    running_ = false;  // the next add() starts a new thread
                    return;
                }
                const Clock::time_point now = Clock::now();
                for (const auto& w : watches_) {
                    const uint64_t serial = w->serial.load();
                    if (serial != w->seenSerial) {
                        w->seenSerial = serial;
                        w->seenSince = now;
                    } else if ((serial & 1) &&
                               std::chrono::duration<double>(now - w->seenSince).count() >= w->limitSeconds) {
                        // Once per limit: a bare `except:` in the student's loop may swallow the first one.
                        w->seenSince = now;
                        overdue.push_back(w);
                    }
                }
            }
            // Without the lock: the thread being interrupted may hold the GIL and want the lock (a new watch).
            for (const auto& w : overdue) {
                const GilLock gil;
                // Still the same call? It may have ended while this thread waited for the GIL.
                if (w->serial.load() != w->seenSerial) continue;
                w->fired = true;
                PyThreadState_SetAsyncExc(w->thread.load(), timeLimitType());
            }
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<std::shared_ptr<CallWatch::State>> watches_;
    bool running_ = false;
};

}  // namespace

CallWatch::CallWatch(double limitSeconds) : state_(std::make_shared<State>()) {
    state_->limitSeconds = limitSeconds;
    {
        const GilLock gil;  // the exception type is made here, before any thread may need it
        (void)timeLimitType();
    }
    Watchdog::instance().add(state_);
}

CallWatch::~CallWatch() {
    Watchdog::instance().remove(state_.get());
}

double CallWatch::limitSeconds() const {
    return state_->limitSeconds;
}

void CallWatch::begin() {
    state_->thread.store(PyThread_get_thread_ident(), std::memory_order_relaxed);
    state_->serial.fetch_add(1);
}

void CallWatch::end() {
    state_->serial.fetch_add(1);
    if (state_->fired.exchange(false)) {
        // Withdraws an exception that has not been raised yet (the call returned first); harmless otherwise.
        PyThreadState_SetAsyncExc(state_->thread.load(), nullptr);
    }
}

bool CallWatch::isTimeLimitError(PyObject* exceptionType) {
    return exceptionType && PyErr_GivenExceptionMatches(exceptionType, timeLimitType());
}

}  // namespace crawlerlab::python

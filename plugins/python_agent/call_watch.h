// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A time limit for every call into a student's Python code. An endless loop in act() would otherwise hang the
// runner thread for good: the GUI could neither stop nor reload the agent. A watchdog thread (one per process,
// running while any watch exists) checks the watches ten times a second and raises CallTimeLimitExceeded in
// the thread whose call has run too long; the call then fails with the traceback of where it was.
#include <atomic>
#include <cstdint>
#include <memory>

#include "python_headers.h"

namespace crawlerlab::python {

class CallWatch {
public:
    /** A watch for calls of at most `limitSeconds`; the interpreter must exist (ensureInterpreter()). */
    explicit CallWatch(double limitSeconds);
    ~CallWatch();
    CallWatch(const CallWatch&) = delete;
    CallWatch& operator=(const CallWatch&) = delete;

    double limitSeconds() const;

    /** A call starts on this thread, which holds the GIL. Cheap: atomic stores only. */
    void begin();
    /**
     * The call returned (the GIL still held). A limit that fired just as it returned is withdrawn, so the
     * exception does not surface in the thread's next call.
     */
    void end();

    /** Whether the Python error being raised is this watch's CallTimeLimitExceeded. */
    static bool isTimeLimitError(PyObject* exceptionType);

    struct State;

private:
    std::shared_ptr<State> state_;
};

/** Calls begin() and end() around one scope. */
class WatchedCall {
public:
    explicit WatchedCall(CallWatch& watch) : watch_(watch) { watch_.begin(); }
    ~WatchedCall() { watch_.end(); }
    WatchedCall(const WatchedCall&) = delete;
    WatchedCall& operator=(const WatchedCall&) = delete;

private:
    CallWatch& watch_;
};

}  // namespace crawlerlab::python

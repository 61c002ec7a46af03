// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The one Python interpreter of the process. The GUI and the CLI may load several Python agents, and the
// crawlerlab module may load one into a Python process that has its interpreter already: every agent shares
// the interpreter there is, and only a process without one gets one (initialised once, never finalised, since
// runner threads may still hold Python objects when the program ends). Whoever initialises it releases the
// GIL at once: after that every call into Python, from any thread, takes the GIL for just that call (GilLock).
#include <QString>

#include "python_headers.h"

namespace crawlerlab::python {

/** Makes sure the process has an interpreter; false and `error` when it cannot be started. Thread-safe. */
bool ensureInterpreter(QString* error);

/**
 * Keeps the calling thread's Python thread state until the thread ends. PyGILState_Release() deletes a thread
 * state its Ensure() created, so without this a runner thread would make and free one for every call (a
 * thousandfold slower than the call itself); with it, each call only takes and gives back the GIL. The GIL held.
 * Only for a thread that Python does not know (a runner's): a Python thread's state is Python's, deleted by
 * Python when the thread ends, before a keeper's thread_local destructor could give it back.
 */
void keepThreadState();

/** Holds the GIL from construction to destruction, on any thread (PyGILState_Ensure / Release). */
class GilLock {
public:
    GilLock() : threadHadState_(PyGILState_GetThisThreadState() != nullptr), state_(PyGILState_Ensure()) {
        if (!threadHadState_) keepThreadState();
    }
    ~GilLock() { PyGILState_Release(state_); }
    GilLock(const GilLock&) = delete;
    GilLock& operator=(const GilLock&) = delete;

private:
    bool threadHadState_;  // Python's own thread, or a runner's whose keeper exists already
    PyGILState_STATE state_;
};

}  // namespace crawlerlab::python

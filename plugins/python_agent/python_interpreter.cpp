// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_interpreter.h"

#include <dlfcn.h>

#include <QCoreApplication>
#include <mutex>

namespace crawlerlab::python {

namespace {
// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(PythonAgent)
};
}  // namespace

namespace {

// This plugin links libpython, but Qt loads plugins with RTLD_LOCAL, so Python's symbols stay invisible to the
// extension modules a student's agent imports (numpy's C parts would fail with "undefined symbol: PyExc_...").
// Opening the already loaded library again with RTLD_GLOBAL makes them visible; the handle is kept for good.
void makePythonSymbolsGlobal() {
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&Py_IsInitialized), &info) && info.dli_fname)
        (void)dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
}

bool initialise(QString* error) {
    makePythonSymbolsGlobal();
#if defined(__SANITIZE_ADDRESS__)
    // In the sanitized build every Python object is a malloc() block, so that AddressSanitizer checks each
    // access and LeakSanitizer sees the pointers between them (CPython's own arenas are mmap()ed and unscanned).
    PyPreConfig preconfig;
    PyPreConfig_InitPythonConfig(&preconfig);
    preconfig.allocator = PYMEM_ALLOCATOR_MALLOC;
    const PyStatus pre = Py_PreInitialize(&preconfig);
    if (PyStatus_Exception(pre)) {
        if (error) *error = Text::tr("cannot start Python: %1").arg(QString::fromUtf8(pre.err_msg));
        return false;
    }
#endif
    PyConfig config;
    PyConfig_InitPythonConfig(&config);
    // The program's own signal handling stays: Ctrl-C still ends the CLI, and the GUI keeps its handlers.
    config.install_signal_handlers = 0;
    config.parse_argv = 0;
    // A crash in an agent's code (ctypes, an extension module) prints the Python traceback of every thread on
    // stderr, so that the student sees the file and line, before the program dies of the signal as it would.
    config.faulthandler = 1;
    PyStatus status = PyConfig_SetString(&config, &config.program_name, L"crawlerlab");
    if (!PyStatus_Exception(status)) status = Py_InitializeFromConfig(&config);
    PyConfig_Clear(&config);
    if (PyStatus_Exception(status)) {
        if (error)
            *error = Text::tr("cannot start Python: %1")
                         .arg(QString::fromUtf8(status.err_msg ? status.err_msg : "unknown error"));
        return false;
    }
    // The initialising thread holds the GIL now; from here on every caller takes it only for its call.
    (void)PyEval_SaveThread();
    return true;
}

}  // namespace

namespace {

// One per thread that called into Python: holds an extra PyGILState count, given back when the thread ends.
struct ThreadStateKeeper {
    ThreadStateKeeper() { (void)PyGILState_Ensure(); }  // the GIL is held: this only counts
    ~ThreadStateKeeper() {
        // A Python process ends its interpreter before its main thread's thread_local objects go.
        if (!Py_IsInitialized()) return;
        const PyGILState_STATE state = PyGILState_Ensure();
        PyGILState_Release(PyGILState_LOCKED);  // the count taken above, while the GIL stays held
        PyGILState_Release(state);              // may free the thread state, and lets go of the GIL
    }
};

}  // namespace

void keepThreadState() {
    thread_local ThreadStateKeeper keeper;
    (void)keeper;
}

bool ensureInterpreter(QString* error) {
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    // Py_IsInitialized() is also true in a Python process that loaded this plugin through the crawlerlab module:
    // then its interpreter is the one, and a second one must never be started.
    if (Py_IsInitialized()) return true;
    return initialise(error);
}

}  // namespace crawlerlab::python

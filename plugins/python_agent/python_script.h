// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A student's agent file, read and run as a fresh module every time it is loaded, so that an edited file is
// picked up without restarting the program (the GUI's Reload). The file is compiled from its text, not
// imported: Python's bytecode cache could keep an edit of the same second, and a student's folder gets no
// __pycache__.
#include <QString>
#include <optional>

#include "call_watch.h"
#include "python_headers.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab::python {

struct PythonScript {
    QString file;                    ///< absolute path
    pybind11::object agentClass;     ///< the file's class Agent
    ParameterDescriptions parameters;  ///< from Agent.parameters

    /**
     * Loads `file` (the GIL held; its top-level code runs under `watch`). Nothing and `error` when the file
     * cannot be read, raises, defines no class Agent with act() and learn() and either q() or values() and
     * policy(), or describes its parameters wrongly; the error names the file and, for Python's errors, the line.
     */
    static std::optional<PythonScript> load(const QString& file, CallWatch& watch, QString* error);
};

}  // namespace crawlerlab::python

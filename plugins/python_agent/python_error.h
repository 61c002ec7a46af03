// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A Python exception as a student needs to read it: where it happened in their file, first, then Python's own
// traceback. The runner shows this text in the GUI's error banner and the CLI prints it on stderr.
#include <QString>

#include "python_headers.h"

namespace crawlerlab::python {

/**
 * Takes the exception being raised (the GIL held) and clears it. The first line names the innermost frame in
 * `scriptFile` (or the innermost frame at all): "my_agent.py, line 12, in act: ZeroDivisionError: division by
 * zero"; the lines after it are the traceback. A SyntaxError names its own file and line.
 */
QString takePythonError(const QString& scriptFile);

/** takePythonError() of a pybind11 exception, which holds the exception it took. */
QString describePythonError(pybind11::error_already_set& error, const QString& scriptFile);

}  // namespace crawlerlab::python

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_error.h"

#include <QFileInfo>

namespace crawlerlab::python {

namespace py = pybind11;

namespace {

QString text(const py::handle& object) {
    return QString::fromStdString(py::str(object).cast<std::string>());
}

// "my_agent.py, line 12, in act" for the innermost traceback frame in `scriptFile`, or the innermost of all.
QString whereOf(const py::object& traceback, const QString& scriptFile) {
    if (traceback.is_none()) return QString();
    const py::list frames = py::module_::import("traceback").attr("extract_tb")(traceback);
    if (frames.empty()) return QString();
    py::handle chosen = frames[frames.size() - 1];
    const QString script = QFileInfo(scriptFile).absoluteFilePath();
    for (py::size_t i = frames.size(); i-- > 0;)
        if (QFileInfo(text(frames[i].attr("filename"))).absoluteFilePath() == script) {
            chosen = frames[i];
            break;
        }
    return QStringLiteral("%1, line %2, in %3")
        .arg(QFileInfo(text(chosen.attr("filename"))).fileName(), text(chosen.attr("lineno")),
             text(chosen.attr("name")));
}

QString describe(const py::object& type, const py::object& value, const py::object& traceback,
                 const QString& scriptFile) {
    const QString name = text(type.attr("__name__"));
    QString message = value.is_none() ? QString() : text(value);
    QString where;
    // A SyntaxError happens before any frame of the file runs: its position is in the exception itself (and its
    // text repeats it: "expected ':' (my_agent.py, line 2)", so the message alone is taken).
    if (PyErr_GivenExceptionMatches(type.ptr(), PyExc_SyntaxError) && py::hasattr(value, "filename") &&
        !value.attr("filename").is_none()) {
        where = QStringLiteral("%1, line %2").arg(QFileInfo(text(value.attr("filename"))).fileName(),
                                                  text(value.attr("lineno")));
        if (py::hasattr(value, "msg")) message = text(value.attr("msg"));
    } else {
        where = whereOf(traceback, scriptFile);
    }
    QString summary = message.isEmpty() ? name : name + QStringLiteral(": ") + message;
    if (!where.isEmpty()) summary = where + QStringLiteral(": ") + summary;
    const py::list lines = py::module_::import("traceback").attr("format_exception")(type, value, traceback);
    QString full;
    for (const py::handle& line : lines) full += text(line);
    return summary + QLatin1Char('\n') + full.trimmed();
}

}  // namespace

QString takePythonError(const QString& scriptFile) {
    PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
    PyErr_Fetch(&type, &value, &traceback);
    if (!type) return QStringLiteral("an unknown Python error");
    PyErr_NormalizeException(&type, &value, &traceback);
    const py::object t = py::reinterpret_steal<py::object>(type);
    const py::object v = value ? py::reinterpret_steal<py::object>(value) : py::none();
    const py::object tb = traceback ? py::reinterpret_steal<py::object>(traceback) : py::none();
    try {
        return describe(t, v, tb, scriptFile);
    } catch (const py::error_already_set&) {
        // The traceback module itself failed (e.g. out of memory): the exception's name must do.
        PyErr_Clear();
        return text(t);
    }
}

QString describePythonError(py::error_already_set& error, const QString& scriptFile) {
    error.restore();
    return takePythonError(scriptFile);
}

}  // namespace crawlerlab::python

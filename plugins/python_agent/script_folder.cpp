// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "script_folder.h"

#include <QStringList>
#include <vector>

#include "python_headers.h"

namespace crawlerlab::python {

namespace py = pybind11;

namespace {

// Every folder an agent file was loaded from in this process; read and changed with the GIL held.
QStringList& scriptFolders() {
    static QStringList folders;
    return folders;
}

// The module's file, read from its dictionary: getattr() could run a module's own __getattr__.
QString moduleFile(PyObject* module) {
    if (!PyModule_Check(module)) return QString();
    PyObject* file = PyDict_GetItemString(PyModule_GetDict(module), "__file__");  // borrowed
    if (!file || !PyUnicode_Check(file)) return QString();
    const char* utf8 = PyUnicode_AsUTF8(file);
    if (!utf8) PyErr_Clear();
    return utf8 ? QString::fromUtf8(utf8) : QString();
}

// True when Python found the module `name` through `folder` on sys.path: `folder`/name.py, or a file of the
// package `folder`/top/ that the name's first part names. Source files only: an extension module cannot be
// loaded twice.
bool importedFrom(const QString& name, const QString& file, const QString& folder) {
    if (!file.endsWith(QLatin1String(".py"))) return false;
    const QString top = name.section(QLatin1Char('.'), 0, 0);
    if (file.startsWith(folder + QLatin1Char('/') + top + QLatin1Char('/'))) return true;
    return !name.contains(QLatin1Char('.')) && file == folder + QLatin1Char('/') + name + QLatin1String(".py");
}

}  // namespace

void prepareScriptFolder(const QString& folder) {
    QStringList& folders = scriptFolders();
    if (!folders.contains(folder)) folders << folder;

    const py::module_ sys = py::module_::import("sys");
    const py::dict modules = sys.attr("modules");
    std::vector<py::object> stale;
    for (const auto& [key, module] : py::dict(modules.attr("copy")())) {
        if (!PyUnicode_Check(key.ptr())) continue;
        const QString name = QString::fromStdString(key.cast<std::string>());
        const QString file = moduleFile(module.ptr());
        if (file.isEmpty() || name == QLatin1String("__main__")) continue;
        for (const QString& f : folders)
            if (importedFrom(name, file, f)) {
                stale.push_back(py::reinterpret_borrow<py::object>(key));
                break;
            }
    }
    for (const py::object& name : stale) modules.attr("pop")(name, py::none());

    py::list path = sys.attr("path");
    const py::str entry(folder.toStdString());
    while (path.contains(entry)) path.attr("remove")(entry);
    path.insert(0, entry);
    // The finders remember each folder's listing for a while: a helper file created since must be seen.
    py::module_::import("importlib").attr("invalidate_caches")();
}

}  // namespace crawlerlab::python

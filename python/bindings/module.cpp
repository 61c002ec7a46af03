// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// _crawlerlab: the compiled part of the crawlerlab package. The package's Python files (python/crawlerlab/) build
// the student-facing API on it: make(), solve(), evaluate(), learn(), World and the Gymnasium-style environments.
#include <QCoreApplication>
#include <QStringList>

#include "bindings.h"
#include "sdk/plugin/registry.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {
QStringList& pluginFolders() {
    static QStringList folders;
    return folders;
}
}  // namespace

PluginRegistry& registry() {
    // Never destroyed: objects the plugins made (environments, agents) may live in Python until the very end.
    static PluginRegistry* registry = [] {
        auto* r = new PluginRegistry;
        QStringList folders = pluginFolders();
        for (const QString& folder : PluginRegistry::defaultSearchPaths())
            if (!folders.contains(folder)) folders << folder;
        r->setSearchPaths(folders);
        r->scan();
        return r;
    }();
    return *registry;
}

void setPluginFolders(const QStringList& folders) {
    pluginFolders() = folders;
}

ParameterSet parameterSet(const py::dict& values) {
    ParameterSet set;
    const py::object fspath = py::module_::import("os").attr("fspath");
    for (const auto& item : values) {
        const QString key = item.first.cast<QString>();
        const py::handle v = item.second;
        if (py::isinstance<py::bool_>(v)) set.insert(key, v.cast<bool>());
        else if (py::isinstance<py::int_>(v)) set.insert(key, v.cast<qlonglong>());
        else if (py::isinstance<py::float_>(v)) set.insert(key, v.cast<double>());
        else if (py::isinstance<py::str>(v)) set.insert(key, v.cast<QString>());
        else if (py::hasattr(v, "__fspath__")) set.insert(key, fspath(v).cast<QString>());
        else
            raiseValueError(QStringLiteral("parameter '%1': %2 is not a parameter value (bool, int, float or str)")
                                .arg(key, py::repr(v).cast<QString>()));
    }
    return set;
}

void raiseValueError(const QString& message) {
    throw py::value_error(message.toStdString());
}

}  // namespace crawlerlab::python_module

PYBIND11_MODULE(_crawlerlab, m) {
    using namespace crawlerlab::python_module;
    m.doc() = "CrawlerLab's worlds, planners, environments and learners (the compiled part of crawlerlab)";
    m.def("set_plugin_folders", [](const std::vector<QString>& folders) {
        setPluginFolders(QStringList(folders.begin(), folders.end()));
    });
    bindWorld(m);
    bindPlanning(m);
    bindEnvironments(m);
    bindLearning(m);
    bindPainting(m);
}

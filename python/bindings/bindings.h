// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the parts of the crawlerlab module (_crawlerlab) share: Python's headers in a Qt program, QString as
// Python's str, plugin parameters from keyword arguments, the process's one plugin registry, and the functions
// that add each part's classes and functions to the module.
#pragma push_macro("slots")
#undef slots
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#pragma pop_macro("slots")

#include <QString>
#include <memory>
#include <optional>

#include "sdk/plugin/parameter.h"

namespace pybind11::detail {

/** QString <-> str (UTF-8). */
template <>
struct type_caster<QString> {
    PYBIND11_TYPE_CASTER(QString, const_name("str"));

    bool load(handle source, bool) {
        if (!PyUnicode_Check(source.ptr())) return false;
        Py_ssize_t size = 0;
        const char* utf8 = PyUnicode_AsUTF8AndSize(source.ptr(), &size);
        if (!utf8) {
            PyErr_Clear();
            return false;
        }
        value = QString::fromUtf8(utf8, static_cast<qsizetype>(size));
        return true;
    }

    static handle cast(const QString& text, return_value_policy, handle) {
        const QByteArray utf8 = text.toUtf8();
        return PyUnicode_FromStringAndSize(utf8.constData(), utf8.size());
    }
};

}  // namespace pybind11::detail

namespace crawlerlab {
class Environment;
class PluginRegistry;
class World;
}

namespace crawlerlab::python_module {

/**
 * The plugin registry of this process, scanned at its first use: the SDK's default folders (the installed plugins
 * beside libcrawlerlab-sdk, CRAWLERLAB_PLUGIN_PATH, ...) after the folders set by setPluginFolders().
 */
PluginRegistry& registry();

/** Folders to search before the defaults (the build tree's bin/plugins); only before the first registry(). */
void setPluginFolders(const QStringList& folders);

/** Keyword arguments as plugin parameters: bool, int, float and str (and os.PathLike, as its path). */
ParameterSet parameterSet(const pybind11::dict& values);

/** The world of JSON text from the Python World (world.py); ValueError when it is not one. */
World worldFromJson(const QString& text);

/**
 * The environment `spec` names (the CLI's WORLD spellings, or an environment plugin's id) with `parameters`; the
 * World JSON `world` replaces its model. ValueError with the plugin's message when it cannot be made.
 */
std::unique_ptr<Environment> createEnvironment(const QString& spec, const pybind11::dict& parameters,
                                               const std::optional<QString>& world, QString* pluginId = nullptr);

/** The sdk Environment inside a Python crawlerlab._crawlerlab.Environment; TypeError if it holds none. */
Environment& environmentOf(const pybind11::handle& handle);

/** ValueError with `message`. */
[[noreturn]] void raiseValueError(const QString& message);

void bindWorld(pybind11::module_& m);
void bindPlanning(pybind11::module_& m);
void bindEnvironments(pybind11::module_& m);
void bindLearning(pybind11::module_& m);
void bindPainting(pybind11::module_& m);

}  // namespace crawlerlab::python_module

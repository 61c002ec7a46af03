// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// World files for Python. The Python World (crawlerlab/world.py) edits the canonical JSON that worldToJson()
// writes and hands every edit back to parseWorld(), so that a world edited in Python obeys exactly the rules, and
// gets exactly the messages, of a world file (docs/world-format.md).
#include "bindings.h"
#include "sdk/world_file.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {

QString canonical(const World& world) {
    return QString::fromUtf8(worldToJson(world));
}

World parsed(const QString& text, const QString& source) {
    QString error;
    std::optional<World> world = parseWorld(text.toUtf8(), source, &error);
    if (!world) raiseValueError(error);
    return std::move(*world);
}

}  // namespace

void bindWorld(py::module_& m) {
    m.def(
        "load_world",
        [](const QString& pathOrPreset) {
            QString error;
            const std::optional<World> world = loadWorld(pathOrPreset, &error);
            if (!world) raiseValueError(error);
            return canonical(*world);
        },
        py::arg("path_or_preset"), "A world file or preset:NAME as canonical world JSON; ValueError if it fails.");
    m.def(
        "parse_world", [](const QString& text, const QString& source) { return canonical(parsed(text, source)); },
        py::arg("text"), py::arg("source"), "World JSON checked and written canonically; ValueError naming the key.");
    m.def(
        "save_world",
        [](const QString& text, const QString& path) {
            QString error;
            if (!saveWorld(parsed(text, path), path, &error)) {
                PyErr_SetString(PyExc_OSError, error.toUtf8().constData());
                throw py::error_already_set();
            }
        },
        py::arg("text"), py::arg("path"), "Writes the world atomically (the old file stays if writing fails).");
    m.def("preset_names", [] {
        const QStringList names = presetNames();
        return std::vector<QString>(names.begin(), names.end());
    });
}

/** The world of JSON text from the Python World; ValueError when it is not one. */
World worldFromJson(const QString& text) {
    return parsed(text, QStringLiteral("<World>"));
}

}  // namespace crawlerlab::python_module

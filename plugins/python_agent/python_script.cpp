// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_script.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include "python_error.h"
#include "script_folder.h"
#include "script_parameters.h"

namespace crawlerlab::python {

namespace {
// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(PythonAgent)
};
}  // namespace

namespace py = pybind11;

namespace {

bool fail(QString* error, const QString& message) {
    if (error) *error = message;
    return false;
}

// The module's name: "_crawlerlab_agent_" and the file's name as an identifier. It is put in sys.modules
// (dataclasses and pickle look their classes up there) and never imported by that name.
std::string moduleName(const QFileInfo& info) {
    QString stem = info.completeBaseName();
    stem.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_]")), QStringLiteral("_"));
    return ("_crawlerlab_agent_" + stem).toStdString();
}

// The plugin's own modules are the standard library's: imported before the student's folder goes on sys.path,
// so that a random.py or traceback.py there (or the agent file itself, named so) cannot stand in for them.
void importPluginModules() {
    for (const char* name : {"importlib", "random", "traceback", "types"}) (void)py::module_::import(name);
}

bool hasMethod(const py::object& cls, const char* name) {
    return py::hasattr(cls, name) && PyCallable_Check(cls.attr(name).ptr());
}

bool checkAgentClass(const py::object& module, const QString& shown, PythonScript& script, QString* error) {
    if (!py::hasattr(module, "Agent") || !PyType_Check(module.attr("Agent").ptr()))
        return fail(error, Text::tr("%1 defines no class Agent (the class the python plugin runs)").arg(shown));
    script.agentClass = module.attr("Agent");
    for (const char* method : {"act", "learn"})
        if (!hasMethod(script.agentClass, method))
            return fail(error, Text::tr("%1: class Agent has no method %2()").arg(shown, QLatin1String(method)));
    if (!hasMethod(script.agentClass, "q") &&
        !(hasMethod(script.agentClass, "values") && hasMethod(script.agentClass, "policy")))
        return fail(error, Text::tr("%1: class Agent needs q(), or values() and policy(), for the views to "
                                    "show what it learned")
                               .arg(shown));
    QString why;
    const py::object attribute = py::getattr(script.agentClass, "parameters", py::none());
    const std::optional<ParameterDescriptions> parameters = describeScriptParameters(attribute, &why);
    if (!parameters) return fail(error, QStringLiteral("%1: Agent.%2").arg(shown, why));
    script.parameters = *parameters;
    return true;
}

}  // namespace

std::optional<PythonScript> PythonScript::load(const QString& path, CallWatch& watch, QString* error) {
    const QFileInfo info(path);
    const QString shown = info.fileName();
    QFile source(path);
    if (!source.open(QIODevice::ReadOnly)) {
        fail(error, Text::tr("%1: cannot read it: %2").arg(path, source.errorString()));
        return std::nullopt;
    }
    const QByteArray text = source.readAll();
    PythonScript script;
    script.file = info.absoluteFilePath();
    try {
        importPluginModules();
        prepareScriptFolder(info.absolutePath());
        const std::string name = moduleName(info);
        py::object module = py::module_::import("types").attr("ModuleType")(name);
        module.attr("__file__") = script.file.toStdString();
        py::module_::import("sys").attr("modules")[py::str(name)] = module;
        const py::object builtins = py::module_::import("builtins");
        // compile() takes the bytes, so a coding declaration in the file is honoured (UTF-8 otherwise).
        const py::object code = builtins.attr("compile")(py::bytes(text.constData(), static_cast<size_t>(text.size())),
                                                         script.file.toStdString(), "exec");
        {
            const WatchedCall call(watch);
            builtins.attr("exec")(code, module.attr("__dict__"));
        }
        if (!checkAgentClass(module, shown, script, error)) return std::nullopt;
    } catch (py::error_already_set& e) {
        const bool timedOut = e.matches(PyExc_BaseException) && CallWatch::isTimeLimitError(e.type().ptr());
        const QString described = describePythonError(e, script.file);
        fail(error, timedOut ? Text::tr("%1: its top-level code did not finish within %2 s: %3")
                                   .arg(shown)
                                   .arg(watch.limitSeconds())
                                   .arg(described)
                             : described);
        return std::nullopt;
    }
    return script;
}

}  // namespace crawlerlab::python

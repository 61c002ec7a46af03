// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_agent_plugin.h"

#include <QFileInfo>

#include "python_agent.h"
#include "python_interpreter.h"
#include "python_script.h"

namespace crawlerlab {

namespace {
const char* const kTimeLimit = "time_limit";
const double kDefaultTimeLimit = 10;
}  // namespace

ParameterDescriptions PythonAgentPlugin::parameters() const {
    return {
        ParameterDescription::text(QLatin1String(scriptFileKey()), tr("Python file"), QString(),
                                   tr("The .py file whose class Agent learns (docs/python.md)")),
        ParameterDescription::real(QLatin1String(kTimeLimit), tr("Time limit per call (s)"), kDefaultTimeLimit, 0.05,
                                   3600,
                                   tr("A call into the agent (act, learn, ...) that takes longer is stopped, and "
                                      "the run with it, showing where the code was")),
    };
}

bool PythonAgentPlugin::runs(const QString& file) const {
    return QFileInfo(file).suffix() == QLatin1String("py");
}

std::optional<ParameterDescriptions> PythonAgentPlugin::scriptParameters(const QString& file, QString* error) const {
    if (!python::ensureInterpreter(error)) return std::nullopt;
    ParameterDescriptions all = parameters();
    python::CallWatch watch(kDefaultTimeLimit);
    std::optional<python::PythonScript> script;
    {
        const python::GilLock gil;
        script = python::PythonScript::load(file, watch, error);
        if (!script) return std::nullopt;
        script->agentClass = pybind11::object();  // released while the GIL is held
    }
    for (const ParameterDescription& d : script->parameters) {
        for (const ParameterDescription& own : all)
            if (own.key == d.key) {
                if (error)
                    *error = tr("%1: Agent.parameters['%2']: '%2' is the python plugin's own parameter; choose "
                                "another name")
                                 .arg(QFileInfo(file).fileName(), d.key);
                return std::nullopt;
            }
        all << d;
    }
    return all;
}

std::unique_ptr<Agent> PythonAgentPlugin::create(const ParameterSet& parameters, QString* error) const {
    const QString file = parameters.value(QLatin1String(scriptFileKey())).toString();
    // Without a file (the registry's trial with the defaults, an empty choice in the GUI): an agent whose
    // reset() says what is missing, and no interpreter started for it.
    ParameterDescriptions descriptions = this->parameters();
    if (!file.isEmpty()) {
        const std::optional<ParameterDescriptions> described = scriptParameters(file, error);
        if (!described) return nullptr;
        descriptions = *described;
    }
    const std::optional<ParameterSet> resolved = resolveParameters(descriptions, parameters, error);
    if (!resolved) return nullptr;
    return std::make_unique<python::PythonAgent>(descriptions, *resolved);
}

}  // namespace crawlerlab

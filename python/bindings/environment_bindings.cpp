// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The environment plugins for Python, made through the registry from the CLI's spellings (sdk/plugin/
// plugin_choice.h) or a plugin id. crawlerlab/env.py wraps an Environment in the Gymnasium-style API.
#include <QFileInfo>

#include "bindings.h"
#include "sdk/plugin/plugin_choice.h"
#include "sdk/plugin/registry.h"
#include "sdk/world.h"
#include "sdk/world_file.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {

/** One environment plugin's object, owned by Python. */
struct PyEnvironment {
    std::unique_ptr<Environment> environment;
    QString plugin;

    Environment& get() const { return *environment; }
    // An environment without a model is a robot: its step waits for the radio, so other Python threads may run.
    bool slow() const { return environment->model() == nullptr; }
};

QString availableText(core::ActionMask mask) {
    QStringList names;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::hasAction(mask, a)) names << QStringLiteral("%1 (%2)").arg(a).arg(QLatin1String(core::actionName(a)));
    return names.isEmpty() ? QStringLiteral("none") : names.join(QStringLiteral(", "));
}

}  // namespace

std::unique_ptr<Environment> createEnvironment(const QString& spec, const py::dict& keywords,
                                               const std::optional<QString>& worldJson, QString* pluginId) {
    PluginRegistry& plugins = registry();
    EnvironmentChoice choice;
    if (plugins.environmentPlugin(spec) && !QFileInfo(spec).exists())
        choice.plugin = spec;  // a plugin id: "serial-crawler", "gridworld", ...
    else
        choice = environmentChoice(spec);
    const ParameterSet given = parameterSet(keywords);
    for (auto it = given.cbegin(); it != given.cend(); ++it) choice.parameters.insert(it.key(), it.value());
    EnvironmentPlugin* plugin = plugins.environmentPlugin(choice.plugin);
    if (!plugin)
        raiseValueError(QStringLiteral("the %1 environment plugin is not loaded (see crawlerlab.plugins())").arg(choice.plugin));
    QString error;
    const std::optional<ParameterSet> resolved = resolveParameters(plugin->parameters(), choice.parameters, &error);
    if (!resolved) raiseValueError(QStringLiteral("%1: %2").arg(spec, error));
    std::unique_ptr<Environment> environment;
    {
        const py::gil_scoped_release release;  // the serial crawler says Hello to the robot here
        environment = plugin->create(*resolved, &error);
    }
    if (!environment) raiseValueError(error);
    if (worldJson && !environment->replaceModel(worldFromJson(*worldJson), &error))
        raiseValueError(error.isEmpty() ? QStringLiteral("%1 cannot take a World").arg(choice.plugin) : error);
    if (pluginId) *pluginId = choice.plugin;
    return environment;
}

namespace {

PyEnvironment makeEnvironment(const QString& spec, const py::dict& keywords, const std::optional<QString>& worldJson) {
    PyEnvironment e;
    e.environment = createEnvironment(spec, keywords, worldJson, &e.plugin);
    return e;
}

py::dict recordDict(const PluginRecord& r) {
    py::dict d;
    d["id"] = r.id;
    d["kind"] = r.kind;
    d["name"] = r.name;
    d["version"] = r.version;
    d["file"] = r.file;
    d["status"] = r.status;
    d["reason"] = r.reason;
    return d;
}

}  // namespace

void bindEnvironments(py::module_& m) {
    py::class_<PyEnvironment>(m, "Environment", "An environment plugin's object (crawlerlab.make() wraps it)")
        .def_property_readonly("name", [](const PyEnvironment& e) { return e.get().name(); })
        .def_property_readonly("plugin", [](const PyEnvironment& e) { return e.plugin; })
        .def_property_readonly("rows", [](const PyEnvironment& e) { return e.get().rows(); })
        .def_property_readonly("cols", [](const PyEnvironment& e) { return e.get().cols(); })
        .def_property_readonly("animated", [](const PyEnvironment& e) { return e.get().animation() != nullptr; })
        .def("seed", [](PyEnvironment& e, uint32_t seed) { e.get().seed(seed); }, py::arg("seed"))
        .def("reset",
             [](PyEnvironment& e) {
                 if (!e.slow()) return e.get().reset();
                 const py::gil_scoped_release release;
                 return e.get().reset();
             })
        .def("available_actions",
             [](const PyEnvironment& e, core::StateId state) { return int(e.get().availableActions(state)); },
             py::arg("state"), "The actions of `state` as a bit mask (bit a for action a)")
        .def(
            "step",
            [](PyEnvironment& e, core::StateId state, int action) {
                const core::ActionMask available = e.get().availableActions(state);
                if (action < 0 || action >= core::kActionCount || !core::hasAction(available, action))
                    raiseValueError(QStringLiteral("action %1 is not available in state %2; available: %3 "
                                                   "(info['action_mask'] marks them)")
                                        .arg(action)
                                        .arg(state)
                                        .arg(availableText(available)));
                StepResult r;
                if (e.slow()) {
                    const py::gil_scoped_release release;
                    r = e.get().step(state, action);
                } else {
                    r = e.get().step(state, action);
                }
                if (r.next == core::kNoState)
                    raiseValueError(QStringLiteral("the environment refused action %1 in state %2").arg(action).arg(state));
                return py::make_tuple(r.next, static_cast<double>(r.reward), r.terminal);
            },
            py::arg("state"), py::arg("action"), "(next state, reward, terminal) of taking `action` in `state`")
        .def("model",
             [](const PyEnvironment& e) -> std::optional<QString> {
                 const World* model = e.get().model();
                 if (!model) return std::nullopt;
                 return QString::fromUtf8(worldToJson(*model));
             })
        .def(
            "replace_model",
            [](PyEnvironment& e, const QString& worldJson) {
                QString error;
                if (!e.get().replaceModel(worldFromJson(worldJson), &error))
                    raiseValueError(error.isEmpty() ? QStringLiteral("this environment cannot take a World") : error);
            },
            py::arg("world"))
        .def("displacement",
             [](const PyEnvironment& e, core::StateId state, int action) {
                 const EnvironmentAnimation* a = e.get().animation();
                 return a ? a->displacement(state, action) : 0.0;
             });

    m.def("make_environment", &makeEnvironment, py::arg("spec"), py::arg("parameters"), py::arg("world") = py::none(),
          "The environment `spec` names (the CLI's WORLD spellings, or an environment plugin's id), with the "
          "plugin's parameters; a World's JSON replaces its model.");
    m.def("plugins", [] {
        py::list list;
        for (const PluginRecord& r : registry().records()) list.append(recordDict(r));
        return list;
    });
    m.def(
        "plugin_parameters",
        [](const QString& id) {
            const AgentPlugin* agent = registry().agentPlugin(id);
            const EnvironmentPlugin* environment = registry().environmentPlugin(id);
            if (!agent && !environment) raiseValueError(QStringLiteral("no plugin '%1' is loaded").arg(id));
            py::list list;
            for (const ParameterDescription& d : agent ? agent->parameters() : environment->parameters()) {
                py::dict p;
                p["key"] = d.key;
                p["label"] = d.label;
                p["type"] = parameterTypeName(d.type);
                p["default"] = d.defaultValue.toString();
                p["min"] = d.minimum.isValid() ? py::cast(d.minimum.toDouble()) : py::none();
                p["max"] = d.maximum.isValid() ? py::cast(d.maximum.toDouble()) : py::none();
                p["choices"] = std::vector<QString>(d.choices.begin(), d.choices.end());
                p["help"] = d.help;
                list.append(p);
            }
            return list;
        },
        py::arg("id"), "The parameters plugin `id` describes: key, label, type, default, min, max, choices, help");
}

/** The Environment object inside `handle` (for painting and learning); TypeError if it is none. */
Environment& environmentOf(const py::handle& handle) {
    return handle.cast<PyEnvironment&>().get();
}

}  // namespace crawlerlab::python_module

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "plugin_setup.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "sdk/world.h"

namespace crawlerlab::cli {

namespace {
// Which environment plugin a WORLD argument names, and with what parameters: "crawler:carpet|table|snow|cs188"
// is the kinematic crawler on that surface; "crawler" and "crawler:NAME" otherwise the reward-table crawler on a
// preset (flat by default, the paper's Figures 9 and 10); anything else a world file or preset for gridworld.
struct EnvironmentChoice {
    QString plugin;
    ParameterSet parameters;
};

EnvironmentChoice environmentChoice(const QString& arg) {
    static const QStringList kKinematicSurfaces = {"carpet", "table", "snow", "cs188"};
    if (arg == "crawler") return {"crawler-table", {{"table", "flat"}}};
    if (arg.startsWith("crawler:")) {
        const QString name = arg.mid(8);
        if (kKinematicSurfaces.contains(name)) return {"crawler", {{"surface", name}}};
        return {"crawler-table", {{"table", name == "flat" || name == "rough" ? name : "preset:" + name}}};
    }
    return {"gridworld", {{"world", arg}}};
}

bool describes(const ParameterDescriptions& descriptions, const QString& key) {
    for (const ParameterDescription& d : descriptions)
        if (d.key == key) return true;
    return false;
}

// --set gamma=0.9,variant=sarsa
void addSetOption(const QString& text, ParameterSet& parameters) {
    for (const QString& pair : text.split(',', Qt::SkipEmptyParts)) {
        const int eq = pair.indexOf('=');
        if (eq <= 0)
            throw UsageError(
                QCoreApplication::translate("CrawlerLabCli", "--set: expected key=value, got \"%1\"").arg(pair));
        parameters[pair.left(eq).trimmed()] = pair.mid(eq + 1).trimmed();
    }
}
}  // namespace

PluginSetup::PluginSetup() {
    registry_.scan();
}

LearningSetup PluginSetup::learningSetup(const Arguments& a, uint32_t seed) {
    QString id = a.text("algorithm", "valueiteration");
    ParameterSet parameters;
    if (QFileInfo(id).isFile()) {
        const PluginRecord record = registry_.scanFile(id);
        if (!record.loaded())
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--algorithm %1: %2").arg(id, record.reason));
        id = record.id;
    } else if (id == "sarsa" && !registry_.agentPlugin(id)) {
        id = "qlearning";
        parameters["variant"] = "sarsa";
    }
    AgentPlugin* agentPlugin = registry_.agentPlugin(id);
    if (!agentPlugin && registry_.environmentPlugin(id))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--algorithm %1: this plugin is an environment, not an "
                                                     "algorithm (see crawlerlab-cli plugins)")
                             .arg(id));
    if (!agentPlugin && (id.contains('/') || id.endsWith(QStringLiteral(".so"))))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--algorithm %1: no such file").arg(id));
    if (!agentPlugin)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--algorithm: unknown algorithm \"%1\" (loaded: %2; see "
                                                     "crawlerlab-cli plugins)")
                             .arg(id, registry_.agentIds().join(", ")));
    const ParameterDescriptions described = agentPlugin->parameters();
    for (const char* key : {"gamma", "epsilon", "alpha"}) {
        if (!a.has(key)) continue;
        if (!describes(described, key))
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: the algorithm %2 has no parameter %1")
                                 .arg(key, id));
        parameters[key] = a.text(key);
    }
    if (a.has("set")) addSetOption(a.text("set"), parameters);

    LearningSetup setup;
    QString error;
    setup.agent = agentPlugin->create(parameters, &error);
    if (!setup.agent)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--algorithm %1: %2").arg(id, error));
    setup.agent->seed(seed);
    setup.environment = environment(a.positional()[0], seed);
    const World* model = setup.environment->model();
    for (core::CellKind k : model->cells) setup.episodic = setup.episodic || k == core::CellKind::Terminal;
    return setup;
}

std::unique_ptr<Environment> PluginSetup::environment(const QString& world, uint32_t seed) {
    const EnvironmentChoice choice = environmentChoice(world);
    EnvironmentPlugin* plugin = registry_.environmentPlugin(choice.plugin);
    if (!plugin)
        throw UsageError(QCoreApplication::translate(
                             "CrawlerLabCli", "the %1 environment plugin is not loaded (see crawlerlab-cli plugins)")
                             .arg(choice.plugin));
    QString error;
    std::unique_ptr<Environment> environment = plugin->create(choice.parameters, &error);
    if (!environment) throw UsageError(error);
    environment->seed(seed);
    return environment;
}

}  // namespace crawlerlab::cli

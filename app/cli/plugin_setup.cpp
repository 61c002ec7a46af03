// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "plugin_setup.h"

#include <QFileInfo>

#include "sdk/world.h"

namespace crawlerlab::cli {

namespace {
// "crawler" and "crawler:NAME" are the reward-table crawler on a surface preset (flat by default).
QString worldSource(const QString& arg) {
    if (arg == "crawler") return "preset:flat";
    if (arg.startsWith("crawler:")) return "preset:" + arg.mid(8);
    return arg;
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
        if (eq <= 0) throw UsageError(QString("--set: expected key=value, got \"%1\"").arg(pair));
        parameters[pair.left(eq).trimmed()] = pair.mid(eq + 1).trimmed();
    }
}
}  // namespace

PluginSetup::PluginSetup() { registry_.scan(); }

LearningSetup PluginSetup::learningSetup(const Arguments& a, uint32_t seed) {
    QString id = a.text("algorithm", "valueiteration");
    ParameterSet parameters;
    if (QFileInfo(id).isFile()) {
        const PluginRecord record = registry_.scanFile(id);
        if (!record.loaded()) throw UsageError(QString("--algorithm %1: %2").arg(id, record.reason));
        id = record.id;
    } else if (id == "sarsa" && !registry_.agentPlugin(id)) {
        id = "qlearning";
        parameters["variant"] = "sarsa";
    }
    AgentPlugin* agentPlugin = registry_.agentPlugin(id);
    if (!agentPlugin || registry_.environmentPlugin("gridworld") == nullptr) {
        if (!agentPlugin)
            throw UsageError(QString("--algorithm: unknown algorithm \"%1\" (loaded: %2; see crawlerlab-cli plugins)")
                                 .arg(id, registry_.agentIds().join(", ")));
        throw UsageError("the gridworld environment plugin is not loaded (see crawlerlab-cli plugins)");
    }
    const ParameterDescriptions described = agentPlugin->parameters();
    for (const char* key : {"gamma", "epsilon", "alpha"}) {
        if (!a.has(key)) continue;
        if (!describes(described, key))
            throw UsageError(QString("--%1: the algorithm %2 has no parameter %1").arg(key, id));
        parameters[key] = a.text(key);
    }
    if (a.has("set")) addSetOption(a.text("set"), parameters);

    LearningSetup setup;
    QString error;
    setup.agent = agentPlugin->create(parameters, &error);
    if (!setup.agent) throw UsageError(QString("--algorithm %1: %2").arg(id, error));
    setup.agent->seed(seed);
    const ParameterSet world = {{"world", worldSource(a.positional()[0])}};
    setup.environment = registry_.environmentPlugin("gridworld")->create(world, &error);
    if (!setup.environment) throw UsageError(error);
    setup.environment->seed(seed);
    const World* model = setup.environment->model();
    for (core::CellKind k : model->cells) setup.episodic = setup.episodic || k == core::CellKind::Terminal;
    return setup;
}

}  // namespace crawlerlab::cli

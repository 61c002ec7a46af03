// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/plugin_choice.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>

#include "sdk/plugin/script_agent.h"

namespace crawlerlab {

EnvironmentChoice environmentChoice(const QString& arg) {
    static const QStringList kKinematicSurfaces = {QStringLiteral("carpet"), QStringLiteral("table"),
                                                   QStringLiteral("snow"), QStringLiteral("cs188")};
    const QString table = QStringLiteral("table");
    if (arg == QLatin1String("crawler")) return {QStringLiteral("crawler-table"), {{table, QStringLiteral("flat")}}};
    if (arg.startsWith(QLatin1String("crawler:"))) {
        const QString name = arg.mid(8);
        if (kKinematicSurfaces.contains(name)) return {QStringLiteral("crawler"), {{QStringLiteral("surface"), name}}};
        const bool paper = name == QLatin1String("flat") || name == QLatin1String("rough");
        return {QStringLiteral("crawler-table"), {{table, paper ? name : QStringLiteral("preset:") + name}}};
    }
    return {QStringLiteral("gridworld"), {{QStringLiteral("world"), arg}}};
}

AgentChoice agentChoice(PluginRegistry& registry, const QString& algorithm) {
    AgentChoice choice;
    choice.id = algorithm;
    if (QFileInfo(algorithm).isFile()) {
        const QString runner = registry.scriptAgentPluginFor(algorithm);
        if (!runner.isEmpty()) {
            // A script: its plugin runs it, and the parameters it describes join the plugin's own.
            const std::optional<ParameterDescriptions> described =
                registry.scriptAgentPlugin(runner)->scriptParameters(algorithm, &choice.error);
            if (!described) return choice;
            choice.id = runner;
            choice.plugin = registry.agentPlugin(runner);
            choice.parameters[QLatin1String(scriptFileKey())] = QFileInfo(algorithm).absoluteFilePath();
            choice.descriptions = *described;
            return choice;
        }
        if (algorithm.endsWith(QLatin1String(".py"))) {
            // Said plainly: otherwise the registry would call the student's file "not a Qt plugin".
            choice.error = QCoreApplication::translate("PluginChoice",
                                                       "the python agent plugin, which runs .py files, is not loaded");
            return choice;
        }
        const PluginRecord record = registry.scanFile(algorithm);
        if (!record.loaded()) {
            choice.error = record.reason;
            return choice;
        }
        choice.id = record.id;
    } else if ((algorithm.endsWith(QLatin1String(".py")) || algorithm.endsWith(QLatin1String(".so")) ||
                algorithm.contains(QLatin1Char('/'))) &&
               !registry.agentPlugin(algorithm)) {
        // A student's mistyped file name: say so, rather than "unknown algorithm" with the list of plugins.
        choice.error = QCoreApplication::translate("PluginChoice", "%1: no such file").arg(algorithm);
        return choice;
    } else if (algorithm == QLatin1String("sarsa") && !registry.agentPlugin(algorithm)) {
        choice.id = QStringLiteral("qlearning");
        choice.parameters[QStringLiteral("variant")] = QStringLiteral("sarsa");
    }
    choice.plugin = registry.agentPlugin(choice.id);
    if (choice.plugin)
        choice.descriptions = choice.plugin->parameters();
    else if (registry.environmentPlugin(choice.id))
        choice.error = QCoreApplication::translate("PluginChoice",
                                                   "%1 is an environment, not an algorithm (an environment is "
                                                   "chosen as the world)")
                           .arg(choice.id);
    return choice;
}

}  // namespace crawlerlab

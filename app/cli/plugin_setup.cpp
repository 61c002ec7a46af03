// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "plugin_setup.h"

#include <QCoreApplication>

#include "sdk/plugin/plugin_choice.h"
#include "sdk/plugin/plugin_factory.h"
#include "sdk/world.h"
#include "sdk/world_file.h"
#include "terminal_text.h"

namespace crawlerlab::cli {

namespace {
bool describes(const ParameterDescriptions& descriptions, const QString& key) {
    for (const ParameterDescription& d : descriptions)
        if (d.key == key) return true;
    return false;
}

// --set gamma=0.9,variant=sarsa. A key given twice, in --set or also by its own option (--gamma), is refused as a
// key twice in an experiment file is: which one was meant is not for the program to guess.
void addSetOption(const QString& text, ParameterSet& parameters, const QStringList& givenByOptions) {
    QStringList seen;
    for (const QString& pair : text.split(',', Qt::SkipEmptyParts)) {
        const int eq = pair.indexOf('=');
        if (eq <= 0)
            throw UsageError(
                QCoreApplication::translate("CrawlerLabCli", "--set: expected key=value, got \"%1\"").arg(pair));
        const QString key = pair.left(eq).trimmed();
        if (seen.contains(key))
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--set: %1 is given twice").arg(key));
        if (givenByOptions.contains(key))
            throw UsageError(
                QCoreApplication::translate("CrawlerLabCli", "--set: %1 is given by --%1 too; give it once").arg(key));
        seen << key;
        // The value untrimmed: " 0.5" is refused as on the rest of the command line.
        parameters[key] = pair.mid(eq + 1);
    }
}
}  // namespace

PluginSetup::PluginSetup() {
    registry_.scan();
}

LearningSetup PluginSetup::learningSetup(const Arguments& a, uint32_t seed) {
    const QString algorithm = a.text("algorithm", "valueiteration");
    const AgentChoice choice = agentChoice(registry_, algorithm);
    if (!choice.error.isEmpty())
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "--algorithm %1: %2").arg(algorithm, choice.error));
    AgentPlugin* agentPlugin = choice.plugin;
    const QString& id = choice.id;
    // A plugin that is there but did not load is named with its reason, never as unknown (its create() threw).
    if (!agentPlugin && !registry_.failureOf(id).isEmpty())
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "--algorithm: the plugin \"%1\" did not load: %2")
                             .arg(id, registry_.failureOf(id)));
    if (!agentPlugin)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--algorithm: unknown algorithm \"%1\" (loaded: %2; see "
                                                     "crawlerlab-cli plugins)")
                             .arg(id, registry_.agentIds().join(", ")));
    ParameterSet parameters = choice.parameters;
    const ParameterDescriptions& described = choice.descriptions;
    QStringList givenByOptions;
    for (const char* key : {"gamma", "epsilon", "alpha"}) {
        if (!a.has(key)) continue;
        if (!describes(described, key))
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: the algorithm %2 has no parameter %1")
                                 .arg(key, algorithm));
        parameters[key] = a.text(key);
        givenByOptions << QString::fromLatin1(key);
    }
    if (a.has("set")) addSetOption(a.text("set"), parameters, givenByOptions);

    LearningSetup setup;
    QString error;
    setup.agent = createAgent(*agentPlugin, id, parameters, seed, &error);
    if (!setup.agent)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--algorithm %1: %2").arg(algorithm, error));
    // The names are for messages only: a line break or an escape sequence in a plugin's id must not split or
    // colour the line that names it (also in the watching process's message, which reads them off the board).
    setup.names.agent = displayText(id);
    setup.names.environment = displayText(environmentChoice(a.positional()[0]).plugin);
    setup.environment = environment(a.positional()[0], seed);
    const World* model = setup.environment->model();
    if (!model)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: the environment has no model to show")
                             .arg(a.positional()[0]));
    for (core::CellKind k : model->cells) setup.episodic = setup.episodic || k == core::CellKind::Terminal;
    return setup;
}

std::unique_ptr<Environment> PluginSetup::environment(const QString& world, uint32_t seed) {
    // crawler:NAME is a surface or a preset's reward table: an unknown NAME is named as the user wrote it.
    const QString surface = world.startsWith(QLatin1String("crawler:")) ? world.mid(8) : QString();
    static const QStringList kNamed = {"carpet", "table", "snow", "cs188", "flat", "rough"};
    if (world.startsWith(QLatin1String("crawler:")) && !kNamed.contains(surface) && !presetNames().contains(surface))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "%1: unknown crawler (the kinematic crawler: crawler:carpet, "
                                                     "table, snow or cs188; a reward table: crawler:flat, rough or "
                                                     "crawler:PRESET)")
                             .arg(world));
    const EnvironmentChoice choice = crawlerlab::environmentChoice(world);
    EnvironmentPlugin* plugin = registry_.environmentPlugin(choice.plugin);
    if (!plugin)
        throw UsageError(QCoreApplication::translate(
                             "CrawlerLabCli", "the %1 environment plugin is not loaded (see crawlerlab-cli plugins)")
                             .arg(choice.plugin));
    QString error;
    std::unique_ptr<Environment> environment =
        createEnvironment(*plugin, choice.plugin, choice.parameters, seed, &error);
    if (!environment) throw UsageError(error);
    return environment;
}

}  // namespace crawlerlab::cli

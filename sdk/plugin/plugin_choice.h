// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// From the words a person types to plugins: a WORLD ("preset:flat", "crawler:carpet", a world file) names an
// environment plugin and its parameters, an --algorithm (an id, "sarsa", a plugin file, a script such as
// my_agent.py) an agent plugin with the parameters the name itself sets. The CLI, the GUI and the Python module
// all read these words through here, so that they mean the same everywhere (docs/cli.md).
#include <QString>

#include "sdk/plugin/registry.h"

namespace crawlerlab {

/** The environment plugin a WORLD names, with the parameters the name sets. */
struct EnvironmentChoice {
    QString plugin;
    ParameterSet parameters;
};

/**
 * "crawler:carpet|table|snow|cs188": the kinematic crawler on that surface; "crawler" and "crawler:NAME" otherwise
 * the reward-table crawler on a preset (flat by default, the paper's Figures 9 and 10); anything else a world file
 * or preset:NAME for the grid world.
 */
CRAWLERLAB_SDK_EXPORT EnvironmentChoice environmentChoice(const QString& world);

/** The agent plugin an --algorithm names. */
struct AgentChoice {
    AgentPlugin* plugin = nullptr;  ///< null when nothing of that name is loaded, or `error` says why
    QString id;                     ///< the plugin's id (for a name that is not loaded: the name)
    ParameterSet parameters;        ///< what the name sets: variant=sarsa, or the script's file
    /** Every parameter the agent takes: the plugin's, or for a script the plugin's and the script's own. */
    ParameterDescriptions descriptions;
    QString error;  ///< why a plugin file or a script cannot be used; empty for an unknown id
};

/**
 * What `algorithm` names: a loaded plugin's id; "sarsa" (the qlearning plugin's SARSA variant, unless a plugin
 * has that id); a plugin file, loaded now; or a script file that a loaded script plugin runs (read now, for its
 * parameters).
 */
CRAWLERLAB_SDK_EXPORT AgentChoice agentChoice(PluginRegistry& registry, const QString& algorithm);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An agent plugin whose algorithms are not compiled into it but read from a
// student's script file (the `python` plugin runs a `.py` file). Such a plugin
// also implements AgentPlugin; its agents take the file as the parameter
// "file", and the parameters the file itself describes come on top of the
// plugin's own, so the CLI's --set and the GUI's parameter editor reach them.
#include <QString>
#include <QtPlugin>
#include <optional>

#include "sdk/plugin/parameter.h"

namespace crawlerlab {

/** The key of the script file among an agent's parameters. */
inline const char* scriptFileKey() { return "file"; }

class ScriptAgentPlugin {
public:
    virtual ~ScriptAgentPlugin() = default;

    /** Whether `file` is a script this plugin runs (decided by its name, e.g. "*.py"). */
    virtual bool runs(const QString& file) const = 0;

    /**
     * Every parameter an agent from `file` takes: the plugin's own (the file, limits) followed by those the
     * script describes. Reads the file now; nothing and `error` (naming the file and line) when it cannot.
     */
    virtual std::optional<ParameterDescriptions> scriptParameters(const QString& file, QString* error) const = 0;
};

}  // namespace crawlerlab

#define CRAWLERLAB_SCRIPT_AGENT_PLUGIN_IID "org.crawlerlab.ScriptAgentPlugin/1.0"
Q_DECLARE_INTERFACE(crawlerlab::ScriptAgentPlugin, CRAWLERLAB_SCRIPT_AGENT_PLUGIN_IID)

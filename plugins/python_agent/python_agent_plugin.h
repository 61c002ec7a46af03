// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QObject>

#include "sdk/plugin/agent.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab {

/**
 * The "python" agent plugin: runs the class Agent of a .py file (the parameter "file") in the process's one
 * Python interpreter. Its parameters are its own (file, time_limit) and those the file's Agent.parameters
 * describes. Python starts only when a file is loaded, so listing the plugins costs nothing.
 */
class PythonAgentPlugin : public QObject, public AgentPlugin, public ScriptAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::AgentPlugin crawlerlab::ScriptAgentPlugin)

public:
    QString id() const override { return QStringLiteral("python"); }
    QString name() const override { return tr("Python agent"); }
    ParameterDescriptions parameters() const override;
    std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const override;

    bool runs(const QString& file) const override;
    std::optional<ParameterDescriptions> scriptParameters(const QString& file, QString* error) const override;
};

}  // namespace crawlerlab

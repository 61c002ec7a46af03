// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QObject>

#include "sdk/plugin/agent.h"

namespace crawlerlab {

/** The "qlearning" agent plugin: Q-learning (Watkins) or SARSA, by the parameter "variant". */
class QLearningPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("qlearning"); }
    QString name() const override { return tr("Q-learning / SARSA"); }
    ParameterDescriptions parameters() const override;
    std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const override;
};

}  // namespace crawlerlab

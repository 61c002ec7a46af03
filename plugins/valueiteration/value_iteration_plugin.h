// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QObject>

#include "sdk/plugin/agent.h"

namespace crawlerlab {

/**
 * The "valueiteration" agent plugin: Algorithm 1 of the paper as the robot runs it (mode online), the planner
 * on the known model (mode planner) and policy evaluation of the random policy (mode evaluation).
 */
class ValueIterationPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("valueiteration"); }
    QString name() const override { return tr("Value iteration"); }
    ParameterDescriptions parameters() const override;
    std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const override;
};

}  // namespace crawlerlab

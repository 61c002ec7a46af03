// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QObject>

#include "sdk/plugin/agent.h"

namespace crawlerlab {

/**
 * The "nnapprox" agent plugin: a neural network (MLP) approximating V, trained by backpropagation or RPROP,
 * by fitted value iteration on the known model (mode fitted) or as Algorithm 1 learns the rewards (online).
 */
class NnApproxPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("nnapprox"); }
    QString name() const override { return tr("Neural V-function"); }
    ParameterDescriptions parameters() const override;
    std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const override;
};

}  // namespace crawlerlab

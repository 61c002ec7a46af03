// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QObject>

#include "sdk/plugin/environment.h"

namespace crawlerlab {

/** The "gridworld" environment plugin: parameter "world" is a world file path or "preset:NAME". */
class GridWorldPlugin : public QObject, public EnvironmentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_ENVIRONMENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::EnvironmentPlugin)

public:
    QString id() const override { return QStringLiteral("gridworld"); }
    QString name() const override { return tr("Grid world"); }
    ParameterDescriptions parameters() const override;
    std::unique_ptr<Environment> create(const ParameterSet& parameters, QString* error) const override;
};

}  // namespace crawlerlab

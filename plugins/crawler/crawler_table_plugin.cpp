// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "crawler_table_plugin.h"

#include "sdk/world_file.h"
#include "table_crawler_environment.h"

namespace crawlerlab {

ParameterDescriptions CrawlerTablePlugin::parameters() const {
    return {ParameterDescription::text(
        QStringLiteral("table"), tr("Reward table"), QStringLiteral("flat"),
        tr("flat or rough (the paper's Figures 9 and 10), preset:NAME, or a world file (*.world.json), e.g. one "
           "written by crawlerlab-cli tabulate"))};
}

std::unique_ptr<Environment> CrawlerTablePlugin::create(const ParameterSet& parameters, QString* error) const {
    const std::optional<ParameterSet> resolved = resolveParameters(this->parameters(), parameters, error);
    if (!resolved) return nullptr;
    QString table = resolved->value(QStringLiteral("table")).toString();
    if (table == QLatin1String("flat") || table == QLatin1String("rough")) table.prepend(QLatin1String("preset:"));
    std::optional<World> world = loadWorld(table, error);
    if (!world) return nullptr;
    // A reward table is a grid world (the environment the gridworld plugin creates) with the crawler to draw.
    return std::make_unique<TableCrawlerEnvironment>(std::move(*world));
}

}  // namespace crawlerlab

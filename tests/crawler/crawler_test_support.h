// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The crawler environments, created through the in-tree plugins the way the CLI and the GUI create them.
#include <gtest/gtest.h>

#include <QString>
#include <memory>

#include "sdk/plugin/registry.h"

namespace crawlerlab::testing {

inline std::unique_ptr<PluginRegistry> crawlerRegistry() {
    auto registry = std::make_unique<PluginRegistry>();
    registry->setSearchPaths({QStringLiteral(CRAWLERLAB_PLUGIN_DIR)});
    registry->scan();
    return registry;
}

/** The kinematic crawler on `surface` (carpet, table, snow, cs188), seeded; fails the test when it cannot. */
inline std::unique_ptr<Environment> kinematicCrawler(PluginRegistry& registry, const QString& surface,
                                                     uint32_t seed = 1) {
    EnvironmentPlugin* plugin = registry.environmentPlugin(QStringLiteral("crawler"));
    EXPECT_NE(plugin, nullptr) << "the crawler plugin is not loaded from " << CRAWLERLAB_PLUGIN_DIR;
    if (!plugin) return nullptr;
    QString error;
    std::unique_ptr<Environment> environment = plugin->create({{QStringLiteral("surface"), surface}}, &error);
    EXPECT_NE(environment, nullptr) << error.toStdString();
    if (environment) environment->seed(seed);
    return environment;
}

}  // namespace crawlerlab::testing

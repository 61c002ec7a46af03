// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Registries over the in-tree plugins, and over those plus the deliberately broken test plugins.
#include <QString>
#include <QStringList>
#include <memory>

#include "sdk/plugin/registry.h"

namespace crawlerlab::testing {

inline QString inTreePluginDir() {
    return QStringLiteral(CRAWLERLAB_PLUGIN_DIR);
}
inline QString testPluginDir() {
    return QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR);
}

inline std::unique_ptr<PluginRegistry> scannedRegistry(const QStringList& folders) {
    auto registry = std::make_unique<PluginRegistry>();
    registry->setSearchPaths(folders);
    registry->scan();
    return registry;
}

}  // namespace crawlerlab::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The choice a run is built from, on its own so that the session file (and its
// fuzz target, fuzz/) can use it with Qt Core alone, without the session's QObject.
#include <QString>
#include <cstdint>
#include <optional>

#include "sdk/plugin/parameter.h"
#include "sdk/world.h"

namespace crawlerlab::gui {

/** Everything a run is built from. */
struct SessionChoice {
    QString environmentId = QStringLiteral("gridworld");
    ParameterSet environmentParameters;
    QString agentId = QStringLiteral("valueiteration");
    ParameterSet agentParameters;
    uint32_t seed = 1;
    /** The reward editor's world, replacing the one the parameters name; none when not edited. */
    std::optional<World> world;
};

}  // namespace crawlerlab::gui

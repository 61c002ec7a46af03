// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// From a command line to plugins: the registry, the environment for WORLD and
// the agent for --algorithm, with the options turned into plugin parameters.
#include <memory>

#include "arguments.h"
#include "sdk/plugin/registry.h"
#include "sdk/runner/stepper.h"

namespace crawlerlab::cli {

struct LearningSetup {
    std::unique_ptr<Environment> environment;
    std::unique_ptr<Agent> agent;
    bool episodic = false;  ///< the world has terminal cells
    PluginNames names;      ///< the plugins' ids, for the run's messages
};

class PluginSetup {
public:
    /** Scans the default plugin folders (next to the executable, the user's, CRAWLERLAB_PLUGIN_PATH). */
    PluginSetup();

    PluginRegistry& registry() { return registry_; }

    /**
     * The environment for the WORLD argument and the agent for --algorithm
     * (an id, "sarsa" for the qlearning plugin's SARSA variant, or a plugin
     * file), both seeded with `seed`. --gamma, --epsilon, --alpha and --set
     * key=value,... become agent parameters. Throws UsageError.
     */
    LearningSetup learningSetup(const Arguments& arguments, uint32_t seed);

    /**
     * The environment for a WORLD argument, seeded: a world file or preset:NAME (gridworld),
     * crawler:carpet|table|snow|cs188 (the kinematic crawler), crawler[:flat|rough] (the reward-table
     * crawler). Throws UsageError.
     */
    std::unique_ptr<Environment> environment(const QString& world, uint32_t seed);

private:
    PluginRegistry registry_;
};

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Making an agent or an environment from its plugin, guarded: every front end (the CLI, experiments, the GUI)
// creates through these, so a factory that throws, or an environment whose model does not fit its own grid,
// is one clear error instead of a crash. What happens during a run is the Stepper's (sdk/runner/stepper.h).
#include <QString>
#include <cstdint>
#include <memory>

#include "sdk/plugin/agent.h"
#include "sdk/plugin/environment.h"
#include "sdk/sdk_export.h"

namespace crawlerlab {

/**
 * `plugin.create(parameters)`, then seed(`seed`). Returns null and sets `error` when the plugin refuses the
 * parameters (its own reason) or throws ("the algorithm plugin ID threw an exception in create(): ...").
 */
CRAWLERLAB_SDK_EXPORT std::unique_ptr<Agent> createAgent(const AgentPlugin& plugin, const QString& id,
                                                         const ParameterSet& parameters, uint32_t seed, QString* error);

/**
 * The same for an environment, which is also checked: a grid of at least one state, and a model (when it has
 * one) whose size and tables match that grid, so that whatever reads the model by state stays inside it.
 */
CRAWLERLAB_SDK_EXPORT std::unique_ptr<Environment> createEnvironment(const EnvironmentPlugin& plugin, const QString& id,
                                                                     const ParameterSet& parameters, uint32_t seed,
                                                                     QString* error);

/** Why `world` is not a consistent model of a `rows` x `cols` grid (its tables' sizes, its start); empty if it is. */
CRAWLERLAB_SDK_EXPORT QString modelMismatch(const World& world, int rows, int cols);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "q_learning_plugin.h"

#include "q_learning_agent.h"

namespace crawlerlab {

ParameterDescriptions QLearningPlugin::parameters() const {
    return QLearningAgent::parameterDescriptions();
}

std::unique_ptr<Agent> QLearningPlugin::create(const ParameterSet& parameters, QString* error) const {
    auto agent = std::make_unique<QLearningAgent>();
    if (!agent->setParameters(parameters, error)) return nullptr;
    return agent;
}

}  // namespace crawlerlab

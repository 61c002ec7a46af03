// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "value_iteration_plugin.h"

#include "value_iteration_agent.h"

namespace crawlerlab {

ParameterDescriptions ValueIterationPlugin::parameters() const {
    return ValueIterationAgent::parameterDescriptions();
}

std::unique_ptr<Agent> ValueIterationPlugin::create(const ParameterSet& parameters, QString* error) const {
    auto agent = std::make_unique<ValueIterationAgent>();
    if (!agent->setParameters(parameters, error)) return nullptr;
    return agent;
}

}  // namespace crawlerlab

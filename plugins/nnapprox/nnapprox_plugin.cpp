// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "nnapprox_plugin.h"

#include "nnapprox_agent.h"

namespace crawlerlab {

ParameterDescriptions NnApproxPlugin::parameters() const {
    return NnApproxAgent::parameterDescriptions();
}

std::unique_ptr<Agent> NnApproxPlugin::create(const ParameterSet& parameters, QString* error) const {
    auto agent = std::make_unique<NnApproxAgent>();
    if (!agent->setParameters(parameters, error)) return nullptr;
    return agent;
}

}  // namespace crawlerlab

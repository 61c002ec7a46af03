// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A fixture for tests of one agent plugin on the gridworld environment: both
// created through the registry from the in-tree plugin folder, and the
// runner's act / step / learn loop run in the test's own thread.
#include <gtest/gtest.h>

#include <QString>
#include <memory>

#include "sdk/plugin/registry.h"

namespace crawlerlab::testing {

class AgentOnGridWorld : public ::testing::Test {
protected:
    explicit AgentOnGridWorld(const char* agentId) : agentId_(QString::fromLatin1(agentId)) {}

    void SetUp() override {
        registry = std::make_unique<PluginRegistry>();
        registry->setSearchPaths({QStringLiteral(CRAWLERLAB_PLUGIN_DIR)});
        registry->scan();
        ASSERT_NE(registry->environmentPlugin("gridworld"), nullptr);
        ASSERT_NE(registry->agentPlugin(agentId_), nullptr);
    }

    // The agent, reset on a fresh gridworld environment of `world`, both seeded with `seed`.
    void start(const QString& world, const ParameterSet& parameters, uint32_t seed = 1) {
        QString error;
        environment = registry->environmentPlugin("gridworld")->create({{"world", world}}, &error);
        ASSERT_NE(environment, nullptr) << error.toStdString();
        agent = registry->agentPlugin(agentId_)->create(parameters, &error);
        ASSERT_NE(agent, nullptr) << error.toStdString();
        agent->seed(seed);
        environment->seed(seed);
        ASSERT_TRUE(agent->reset(EnvironmentInfo::of(*environment), &error)) << error.toStdString();
        state = environment->reset();
    }

    // `steps` turns of the act / step / learn loop, as the runner drives it.
    void run(int steps) {
        for (int t = 0; t < steps; ++t) {
            const int a = agent->act(state);
            ASSERT_TRUE(core::hasAction(environment->availableActions(state), a)) << "step " << t;
            const StepResult r = environment->step(state, a);
            agent->learn({state, a, r.reward, r.next, r.terminal});
            if (r.terminal || environment->availableActions(r.next) == 0) {
                agent->endEpisode();
                state = environment->reset();
            } else {
                state = r.next;
            }
        }
    }

    std::unique_ptr<PluginRegistry> registry;
    std::unique_ptr<Environment> environment;
    std::unique_ptr<Agent> agent;
    core::StateId state = core::kNoState;

private:
    QString agentId_;
};

}  // namespace crawlerlab::testing

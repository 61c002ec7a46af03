// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The smallest agent there is, for the test plugins: each broken plugin
// differs from a good one in exactly one way, so its reason is the only thing
// that can be wrong with it.
#include "sdk/plugin/agent.h"

namespace crawlerlab::testing {

class FakeAgent : public Agent {
public:
    bool reset(const EnvironmentInfo& environment, QString*) override {
        environment_ = environment;
        return true;
    }
    int act(core::StateId state) override { return core::firstAction(environment_.availableActions(state)); }
    void learn(const Transition&) override {}
    AgentSnapshot snapshot() const override { return {}; }
    bool setParameters(const ParameterSet&, QString*) override { return true; }
    void seed(uint32_t) override {}

private:
    EnvironmentInfo environment_;
};

/** A factory whose create() works; the broken plugins override what they break. */
class FakeAgentPlugin : public AgentPlugin {
public:
    explicit FakeAgentPlugin(const char* id) : id_(QString::fromLatin1(id)) {}
    QString id() const override { return id_; }
    QString name() const override { return QStringLiteral("Test agent ") + id_; }
    ParameterDescriptions parameters() const override { return {}; }
    std::unique_ptr<Agent> create(const ParameterSet&, QString*) const override {
        return std::make_unique<FakeAgent>();
    }

private:
    QString id_;
};

}  // namespace crawlerlab::testing

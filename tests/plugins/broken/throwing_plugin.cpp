// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QObject>
#include <stdexcept>

#include "fake_agent.h"

namespace crawlerlab::testing {

// A factory that throws: the registry must catch it and carry on.
class ThrowingPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "throwing.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    ThrowingPlugin() : FakeAgentPlugin("test-throwing") {}
    std::unique_ptr<Agent> create(const ParameterSet&, QString*) const override {
        throw std::runtime_error("deliberately broken factory");
    }
};

}  // namespace crawlerlab::testing

#include "throwing_plugin.moc"

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// A factory that cannot make its agent.
class NullFactoryPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "null_factory.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    NullFactoryPlugin() : FakeAgentPlugin("test-null-factory") {}
    std::unique_ptr<Agent> create(const ParameterSet&, QString*) const override { return nullptr; }
};

}  // namespace crawlerlab::testing

#include "null_factory_plugin.moc"

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// A good plugin among the broken ones: it must load whatever its neighbours do.
class GoodPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "good.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    GoodPlugin() : FakeAgentPlugin("test-good") {}
};

}  // namespace crawlerlab::testing

#include "good_plugin.moc"

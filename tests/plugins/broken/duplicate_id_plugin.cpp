// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// Claims the id of the in-tree qlearning plugin, which is found first and wins.
class DuplicateIdPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "duplicate_id.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    DuplicateIdPlugin() : FakeAgentPlugin("qlearning") {}
};

}  // namespace crawlerlab::testing

#include "duplicate_id_plugin.moc"

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// Built for a future plugin API: plugin.json says apiVersion 99.
class ApiMismatchPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "api_mismatch.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    ApiMismatchPlugin() : FakeAgentPlugin("test-api-99") {}
};

}  // namespace crawlerlab::testing

#include "api_mismatch_plugin.moc"

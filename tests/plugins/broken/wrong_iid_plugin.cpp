// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// Implements the agent interface but declares another IID, as a plugin of another application would.
class WrongIidPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.example.SomethingElse/1.0" FILE "wrong_iid.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    WrongIidPlugin() : FakeAgentPlugin("test-wrong-iid") {}
};

}  // namespace crawlerlab::testing

#include "wrong_iid_plugin.moc"

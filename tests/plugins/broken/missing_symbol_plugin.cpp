// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

#include <QObject>

#include "fake_agent.h"

namespace crawlerlab::testing {

// Uses a variable no library defines. A data reference is bound when the library is loaded (lazy
// binding only defers functions), so instance() fails while metaData() still reads fine.
extern "C" __attribute__((visibility("default"))) int crawlerlabSymbolThatDoesNotExist;

class MissingSymbolPlugin : public QObject, public FakeAgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "missing_symbol.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    MissingSymbolPlugin() : FakeAgentPlugin("test-missing-symbol") {}
    QString name() const override { return QString::number(crawlerlabSymbolThatDoesNotExist); }
};

}  // namespace crawlerlab::testing

#include "missing_symbol_plugin.moc"

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QObject>

#include "faulty_agent.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab::testing {

// A plugin whose id holds a line break and an escape sequence, and whose agent throws or crashes in its third
// act(): every message naming it must stay on its line and change no colour.
class ControlIdPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "control_id.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("test-\nsplit\x1b[31m"); }
    QString name() const override { return QStringLiteral("Agent with control characters in its id"); }
    ParameterDescriptions parameters() const override {
        const QStringList faults = {QStringLiteral("throw"), QStringLiteral("segfault")};
        return {ParameterDescription::choice("fault", "Fault", faults, faults.front(), "how the agent breaks")};
    }
    std::unique_ptr<Agent> create(const ParameterSet& given, QString* error) const override {
        const std::optional<ParameterSet> p = resolveParameters(parameters(), given, error);
        if (!p) return nullptr;
        return std::make_unique<FaultyAgent>(faultNamed(p->value("fault").toString()), 2);
    }
};

}  // namespace crawlerlab::testing

#include "control_id_plugin.moc"

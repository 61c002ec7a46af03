// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QObject>
#include <csignal>

#include "fault_cases.h"
#include "faulty_agent.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab::testing {

// A plugin whose static destructor crashes as the program ends, only where asked: a finished command must keep
// its exit code (the watching CLI ends its command without running the plugins' destructors).
struct CrashesAtExit {
    ~CrashesAtExit() {
        if (qEnvironmentVariable("CRAWLERLAB_TEST_FAULTY_EXIT") == QLatin1String("segfault")) std::raise(SIGSEGV);
    }
} crashesAtExit;

// A plugin that loads and creates fine, whose agent breaks while it learns (faulty_agent.h): the same broken
// agent for every front end, chosen with the parameters "fault" and "after".
class FaultyPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "faulty.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("test-faulty"); }
    QString name() const override { return QStringLiteral("Faulty test agent"); }
    ParameterDescriptions parameters() const override {
        QStringList faults;
        for (const FaultCase& c : kFaultCases) faults << QString::fromLatin1(c.name);
        for (const FaultCase& c : kProcessFaultCases) faults << QString::fromLatin1(c.name);
        // Without a message of kFaultCases: the tests that use them say what they expect.
        faults << QStringLiteral("ignore-signals-and-hang") << QStringLiteral("fork-and-sleep")
               << QStringLiteral("crash-in-a-thread-later");
        return {ParameterDescription::choice("fault", "Fault", faults, faults.front(), "how the agent breaks"),
                ParameterDescription::integer("after", "Good steps", 5, 0, 1000000000, "act() calls before it does")};
    }
    std::unique_ptr<Agent> create(const ParameterSet& given, QString* error) const override {
        // A plugin that crashes as it is loaded (the registry creates one agent to check it): only where asked.
        if (qEnvironmentVariable("CRAWLERLAB_TEST_FAULTY_CREATE") == QLatin1String("segfault")) std::raise(SIGSEGV);
        const std::optional<ParameterSet> p = resolveParameters(parameters(), given, error);
        if (!p) return nullptr;
        return std::make_unique<FaultyAgent>(faultNamed(p->value("fault").toString()), p->value("after").toLongLong());
    }
};

}  // namespace crawlerlab::testing

#include "faulty_plugin.moc"

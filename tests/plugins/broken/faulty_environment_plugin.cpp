// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QObject>

#include "fault_cases.h"
#include "faulty_environment.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab::testing {

// An environment plugin that loads and creates fine, whose environment breaks while it is stepped
// (faulty_environment.h), chosen with the parameters "fault" and "after".
class FaultyEnvironmentPlugin : public QObject, public EnvironmentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_ENVIRONMENT_PLUGIN_IID FILE "faulty_environment.json")
    Q_INTERFACES(crawlerlab::EnvironmentPlugin)

public:
    QString id() const override { return QStringLiteral("test-faulty-environment"); }
    QString name() const override { return QStringLiteral("Faulty test environment"); }
    ParameterDescriptions parameters() const override {
        QStringList faults;
        for (const EnvironmentFaultCase& c : kEnvironmentFaultCases) faults << QString::fromLatin1(c.name);
        return {ParameterDescription::choice("fault", "Fault", faults, faults.front(), "how the environment breaks"),
                ParameterDescription::integer("after", "Good steps", 5, 0, 1000000000, "step() calls before it does")};
    }
    std::unique_ptr<Environment> create(const ParameterSet& given, QString* error) const override {
        const std::optional<ParameterSet> p = resolveParameters(parameters(), given, error);
        if (!p) return nullptr;
        return std::make_unique<FaultyEnvironment>(environmentFaultNamed(p->value("fault").toString()),
                                                   p->value("after").toLongLong());
    }
};

}  // namespace crawlerlab::testing

#include "faulty_environment_plugin.moc"

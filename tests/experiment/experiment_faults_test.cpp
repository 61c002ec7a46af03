// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// An experiment whose agent breaks: each run stops with the words the GUI's runner and `crawlerlab-cli learn`
// give for the same broken plugin (tests/plugins/broken/fault_cases.h), and is left out of the summary.
#include <gtest/gtest.h>

#include "app/experiment/experiment_runner.h"
#include "tests/plugins/broken/fault_cases.h"

namespace crawlerlab {
namespace {

const PluginRegistry& registryWithTheTestPlugins() {
    static PluginRegistry* registry = [] {
        auto* r = new PluginRegistry();
        r->setSearchPaths({QStringLiteral(CRAWLERLAB_PLUGIN_DIR), QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR)});
        r->scan();
        return r;
    }();
    return *registry;
}

std::optional<ExperimentResults> runExperiment(const QByteArray& file, QString* error) {
    const std::optional<ExperimentSpec> spec = parseExperiment(file, error);
    EXPECT_TRUE(spec) << error->toStdString();
    if (!spec) return std::nullopt;
    ExperimentRunner runner(registryWithTheTestPlugins());
    ExperimentOptions options;
    options.threads = 2;
    return runner.run(*spec, options, error);
}

void expectEveryRunStopped(const std::optional<ExperimentResults>& results, const char* message, const char* name) {
    ASSERT_EQ(results->runs.size(), 2u);
    for (const RunResult& run : results->runs) EXPECT_EQ(run.failure.toStdString(), message) << name;
    ASSERT_EQ(results->values.size(), 1u);
    EXPECT_EQ(results->values[0].runs, 0) << name;
}

TEST(ExperimentFaults, AFaultyAgentStopsEveryRunWithTheMessageEveryFrontEndGives) {
    for (const testing::FaultCase& c : testing::kFaultCases) {
        // The experiment file a student would write around the broken plugin.
        const QByteArray file = QStringLiteral(R"({
            "name": "faulty",
            "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
            "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "%1", "after": %2}},
            "steps": 100,
            "seeds": [1, 2]
        })")
                                    .arg(QString::fromLatin1(c.name))
                                    .arg(c.goodSteps)
                                    .toUtf8();
        QString error;
        const std::optional<ExperimentResults> results = runExperiment(file, &error);
        if (c.atSetup) {
            // The check before any run refuses the experiment, naming the key.
            EXPECT_FALSE(results) << c.name;
            EXPECT_EQ(error.toStdString(), std::string("algorithm: ") + c.message);
            continue;
        }
        ASSERT_TRUE(results) << error.toStdString();
        expectEveryRunStopped(results, c.message, c.name);
    }
}

TEST(ExperimentFaults, AFaultyEnvironmentStopsEveryRunWithTheMessageTheRunnerGives) {
    for (const testing::EnvironmentFaultCase& c : testing::kEnvironmentFaultCases) {
        const QByteArray file = QStringLiteral(R"({
            "name": "faulty",
            "environment": {"plugin": "test-faulty-environment", "parameters": {"fault": "%1", "after": %2}},
            "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "throw", "after": 1000000000}},
            "steps": 100,
            "seeds": [1, 2]
        })")
                                    .arg(QString::fromLatin1(c.name))
                                    .arg(c.goodSteps)
                                    .toUtf8();
        QString error;
        const std::optional<ExperimentResults> results = runExperiment(file, &error);
        if (c.atSetup) {
            EXPECT_FALSE(results) << c.name;
            EXPECT_EQ(error.toStdString(), std::string("environment: ") + c.message);
            continue;
        }
        ASSERT_TRUE(results) << error.toStdString();
        expectEveryRunStopped(results, c.message, c.name);
    }
}

}  // namespace
}  // namespace crawlerlab

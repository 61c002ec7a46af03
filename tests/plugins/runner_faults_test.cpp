// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The Runner when a plugin breaks: every way the test-faulty agent and the test-faulty-environment break stops
// the run (or refuses its setup) with the words the CLI and experiments give too (broken/fault_cases.h), and a
// posted task's plugin call is guarded like a step.
#include <gtest/gtest.h>

#include <stdexcept>

#include "broken/fake_agent.h"
#include "broken/fault_cases.h"
#include "broken/faulty_agent.h"
#include "plugin_test_support.h"
#include "sdk/runner/runner.h"

using namespace crawlerlab;
using crawlerlab::testing::Fault;
using crawlerlab::testing::FaultyAgent;

namespace {
struct Plugins {
    std::unique_ptr<PluginRegistry> registry =
        crawlerlab::testing::scannedRegistry({crawlerlab::testing::inTreePluginDir()});

    std::unique_ptr<Environment> environment(const QString& world, uint32_t seed) {
        QString error;
        auto e = registry->environmentPlugin("gridworld")->create({{"world", world}}, &error);
        EXPECT_TRUE(e) << error.toStdString();
        e->seed(seed);
        return e;
    }
};

// Learns nothing, takes the first action; its setParameters() is a student's bug.
class ThrowingParametersAgent : public crawlerlab::testing::FakeAgent {
public:
    bool setParameters(const ParameterSet&, QString*) override {
        throw std::runtime_error("student bug in setParameters()");
    }
    AgentSnapshot snapshot() const override {
        AgentSnapshot s;
        s.values.assign(25, 0);
        s.policy.assign(25, 0);
        return s;
    }
};
}  // namespace

TEST(Runner, APluginThatThrowsEndsTheRunWithAMessage) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(
        runner.setup(s.environment("preset:flat", 1), std::make_unique<FaultyAgent>(Fault::Throw, 10), {}, &error));
    runner.run(100);
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_EQ(runner.metrics().steps(), 10);
    EXPECT_TRUE(runner.snapshot().failure.contains("student bug in act()")) << runner.snapshot().failure.toStdString();
}

TEST(Runner, NaNFromAPluginEndsTheRunWithAMessage) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 1), std::make_unique<FaultyAgent>(Fault::NaNResidual, 5), {},
                             &error));
    runner.runContinuously(0);
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_EQ(runner.metrics().steps(), 6);
    EXPECT_TRUE(runner.snapshot().failure.contains("NaN")) << runner.snapshot().failure.toStdString();
}

TEST(Runner, AnUnavailableActionEndsTheRunWithAMessage) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 1),
                             std::make_unique<FaultyAgent>(Fault::UnavailableAction, 0), {}, &error));
    runner.run(10);
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_EQ(runner.metrics().steps(), 0);
    EXPECT_TRUE(runner.snapshot().failure.contains("not available")) << runner.snapshot().failure.toStdString();
}

// The GUI's LearningSession hands the plugins to this Runner and shows its failure as it is; the CLI's learn
// command and experiments are tested with the same plugin and the same expected words (tests/cli,
// tests/experiment).
TEST(Runner, TheFaultyPluginStopsTheRunWithTheSameMessageAsTheCliAndExperiments) {
    Plugins s;
    const auto broken = crawlerlab::testing::scannedRegistry({crawlerlab::testing::testPluginDir()});
    AgentPlugin* faulty = broken->agentPlugin("test-faulty");
    ASSERT_TRUE(faulty);
    for (const crawlerlab::testing::FaultCase& c : crawlerlab::testing::kFaultCases) {
        QString error;
        std::unique_ptr<Agent> agent = faulty->create({{"fault", c.name}, {"after", c.goodSteps}}, &error);
        ASSERT_TRUE(agent) << error.toStdString();
        Runner runner;
        QStringList signalled;
        QObject::connect(&runner, &Runner::failed, [&](const QString& message) { signalled << message; });
        RunnerOptions options;
        options.names = {"test-faulty", "gridworld", QString()};
        const bool started = runner.setup(s.environment("preset:flat", 1), std::move(agent), options, &error);
        if (c.atSetup) {
            // Refused at the start, with the same words; nothing runs.
            EXPECT_FALSE(started) << c.name;
            EXPECT_EQ(error.toStdString(), c.message) << c.name;
            continue;
        }
        ASSERT_TRUE(started) << c.name << ": " << error.toStdString();
        runner.run(100);
        ASSERT_TRUE(runner.waitForIdle(20000));
        EXPECT_EQ(runner.snapshot().failure.toStdString(), c.message) << c.name;
        EXPECT_EQ(signalled, QStringList{QString::fromUtf8(c.message)}) << c.name;
        // The failed step is the last one logged only when the agent had learned from it.
        EXPECT_LE(runner.metrics().steps(), c.goodSteps + 1) << c.name;
    }
}

TEST(Runner, TheFaultyEnvironmentStopsTheRunWithTheSameMessageAsExperiments) {
    const auto broken = crawlerlab::testing::scannedRegistry({crawlerlab::testing::testPluginDir()});
    EnvironmentPlugin* faulty = broken->environmentPlugin("test-faulty-environment");
    AgentPlugin* agentPlugin = broken->agentPlugin("test-faulty");
    ASSERT_TRUE(faulty);
    ASSERT_TRUE(agentPlugin);
    for (const crawlerlab::testing::EnvironmentFaultCase& c : crawlerlab::testing::kEnvironmentFaultCases) {
        QString error;
        std::unique_ptr<Environment> environment = faulty->create({{"fault", c.name}, {"after", c.goodSteps}}, &error);
        // An agent that never breaks: the first action of every state.
        std::unique_ptr<Agent> agent = agentPlugin->create({{"fault", "throw"}, {"after", 1000000000}}, &error);
        ASSERT_TRUE(environment && agent) << error.toStdString();
        Runner runner;
        RunnerOptions options;
        options.names = {"test-faulty", "test-faulty-environment", QString()};
        const bool started = runner.setup(std::move(environment), std::move(agent), options, &error);
        if (c.atSetup) {
            EXPECT_FALSE(started) << c.name;
            EXPECT_EQ(error.toStdString(), c.message) << c.name;
            continue;
        }
        ASSERT_TRUE(started) << c.name << ": " << error.toStdString();
        runner.run(100);
        ASSERT_TRUE(runner.waitForIdle(20000));
        EXPECT_EQ(runner.snapshot().failure.toStdString(), c.message) << c.name;
        EXPECT_EQ(runner.metrics().steps(), c.goodSteps) << c.name;
    }
}

// A task posted between steps reaches the plugins through the stepper's guarded calls: one that throws stops
// the run with a message naming the call, and the runner goes on working.
TEST(Runner, APostedTaskWhosePluginThrowsStopsTheRunWithAMessage) {
    Plugins s;
    Runner runner;
    QString error;
    RunnerOptions options;
    options.names = {"test-throwing-parameters", "gridworld", QString()};
    ASSERT_TRUE(
        runner.setup(s.environment("preset:flat", 1), std::make_unique<ThrowingParametersAgent>(), options, &error));
    runner.run(3);
    ASSERT_TRUE(runner.waitForIdle(20000));
    QStringList signalled;
    QObject::connect(&runner, &Runner::failed, [&](const QString& message) { signalled << message; });
    bool refused = true;
    runner.post([&refused](Stepper& stepper) { refused = !stepper.setParameters({{"x", 1}}, nullptr); });
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_TRUE(refused);
    const QString expected =
        "after step 3: the agent test-throwing-parameters threw an exception in "
        "setParameters(): student bug in setParameters()";
    EXPECT_EQ(runner.snapshot().failure, expected);
    EXPECT_EQ(signalled, QStringList{expected});
    runner.run(2);
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_EQ(runner.metrics().steps(), 5);
}

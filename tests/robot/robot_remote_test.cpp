// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Remote mode end to end: the serial-crawler plugin drives crawlerlab-vcrawler
// on a pseudo-terminal, the qlearning plugin learns through the sdk Runner,
// and the link survives the virtual crawler being killed and started again.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <cstdio>
#include <numeric>

#include "plugins/serial_crawler/serial_crawler_environment.h"
#include "sdk/plugin/registry.h"
#include "sdk/runner/runner.h"
#include "tests/robot/virtual_crawler_process.h"

namespace crawlerlab::testing {
namespace {

std::unique_ptr<PluginRegistry> registry() {
    auto r = std::make_unique<PluginRegistry>();
    r->setSearchPaths({QStringLiteral(CRAWLERLAB_PLUGIN_DIR)});
    r->scan();
    for (const PluginRecord& record : r->records())
        if (!record.loaded()) ADD_FAILURE() << record.file.toStdString() << ": " << record.reason.toStdString();
    return r;
}

double mean(const std::vector<StepMetrics>& rows, size_t from, size_t to) {
    double sum = 0;
    for (size_t i = from; i < to; ++i) sum += rows[i].reward;
    return sum / static_cast<double>(to - from);
}

TEST(RobotRemote, ACreateWithoutARobotSaysWhichPortAndWhatFailed) {
    auto plugins = registry();
    EnvironmentPlugin* plugin = plugins->environmentPlugin("serial-crawler");
    ASSERT_NE(plugin, nullptr);
    QString error;
    EXPECT_EQ(plugin->create({{"port", "/nonexistent/tty"}}, &error), nullptr);
    EXPECT_TRUE(error.contains("/nonexistent/tty")) << error.toStdString();
    // The defaults name no port (the registry tries them): every step says so.
    std::unique_ptr<Environment> none = plugin->create({}, &error);
    ASSERT_NE(none, nullptr);
    EXPECT_EQ(none->model(), nullptr);
    EXPECT_THROW(none->step(none->reset(), core::Down), std::runtime_error);
    EXPECT_TRUE(none->name().contains("no port")) << none->name().toStdString();
    // No model: a planner refuses the robot, Q-learning takes it.
    Runner runner;
    ASSERT_NE(plugins->agentPlugin("valueiteration"), nullptr);
    EXPECT_FALSE(runner.setup(std::move(none), plugins->agentPlugin("valueiteration")->create({}, &error),
                              RunnerOptions(), &error));
    EXPECT_TRUE(error.contains("model")) << error.toStdString();
}

TEST(RobotRemote, QLearningLearnsAGaitOnTheVirtualRobotThroughTheRunner) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    auto plugins = registry();
    EnvironmentPlugin* robot = plugins->environmentPlugin("serial-crawler");
    AgentPlugin* qlearning = plugins->agentPlugin("qlearning");
    ASSERT_NE(robot, nullptr);
    ASSERT_NE(qlearning, nullptr);
    QString error;
    std::unique_ptr<Environment> environment = robot->create({{"port", crawler.port}, {"timeout_ms", 400}}, &error);
    ASSERT_NE(environment, nullptr) << error.toStdString();
    EXPECT_EQ(environment->rows(), 5);
    EXPECT_EQ(environment->model(), nullptr);
    std::unique_ptr<Agent> agent = qlearning->create({{"epsilon", 0.2}, {"gamma", 0.9}, {"alpha", 0.5}}, &error);
    ASSERT_NE(agent, nullptr) << error.toStdString();
    Runner runner;
    ASSERT_TRUE(runner.setup(std::move(environment), std::move(agent), RunnerOptions(), &error)) << error.toStdString();
    const long long steps = 1000;
    QElapsedTimer t;
    t.start();
    runner.run(steps);
    ASSERT_TRUE(runner.waitForIdle(120000));
    const std::vector<StepMetrics> rows = runner.metrics().stepRows();
    ASSERT_EQ(static_cast<long long>(rows.size()), steps) << runner.snapshot().failure.toStdString();
    const double first = mean(rows, 0, steps / 10), last = mean(rows, steps - 200, steps);
    std::printf("remote Q-learning: %lld steps in %.1f s, mean reward first %lld steps %.2f, last 200 steps %.2f\n",
                steps, t.elapsed() / 1000.0, steps / 10, first, last);
    // Measured (deterministic: seeded agent, simulated robot): first 0.49, last 3.21 counts per step.
    EXPECT_GT(last, 1.5);
    EXPECT_GT(last, first + 1.0);
}

TEST(RobotRemote, KillingTheRobotSaysDisconnectedAndItReconnectsOnTheSamePath) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    SerialCrawlerOptions o;
    o.port = crawler.port;
    o.timeoutMs = 200;
    o.retries = 3;
    o.reconnectMs = 1500;
    SerialCrawlerEnvironment robot(o);
    QString error;
    ASSERT_TRUE(robot.connect(&error)) << error.toStdString();
    core::StateId s = robot.reset();
    const int action = core::firstAction(robot.availableActions(s));
    EXPECT_NE(robot.step(s, action).next, core::kNoState);

    ASSERT_TRUE(crawler.stop()) << "the killed crawler's port is still there";
    EXPECT_THROW(robot.step(s, action), std::runtime_error);
    EXPECT_TRUE(robot.lastError().contains("disconnected")) << robot.lastError().toStdString();
    EXPECT_TRUE(robot.name().contains("disconnected")) << robot.name().toStdString();
    EXPECT_FALSE(robot.connected());
    // Still nobody there: a call tries again (a Hello every second) and reports the loss once more.
    EXPECT_THROW(robot.step(s, action), std::runtime_error);

    ASSERT_TRUE(crawler.start());
    QElapsedTimer t;
    t.start();
    StepResult r;
    bool back = false;
    while (!back && t.elapsed() < 20000) {
        try {
            s = robot.reset();
            r = robot.step(s, core::firstAction(robot.availableActions(s)));
            back = true;
        } catch (const std::runtime_error&) {
        }
    }
    ASSERT_TRUE(back) << robot.lastError().toStdString();
    EXPECT_NE(r.next, core::kNoState);
    EXPECT_TRUE(robot.connected());
    EXPECT_TRUE(robot.lastError().isEmpty());
    EXPECT_GE(robot.reconnects(), 1);
}

TEST(RobotRemote, ALostLinkStopsTheRunnerWithAMessage) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    auto plugins = registry();
    QString error;
    std::unique_ptr<Environment> environment =
        plugins->environmentPlugin("serial-crawler")
            ->create({{"port", crawler.port}, {"timeout_ms", 200}, {"retries", 2}, {"reconnect_ms", 1000}}, &error);
    ASSERT_NE(environment, nullptr) << error.toStdString();
    std::unique_ptr<Agent> agent = plugins->agentPlugin("qlearning")->create({}, &error);
    Runner runner;
    ASSERT_TRUE(runner.setup(std::move(environment), std::move(agent), RunnerOptions(), &error));
    runner.run(5);
    ASSERT_TRUE(runner.waitForIdle(30000));
    EXPECT_TRUE(runner.snapshot().failure.isEmpty()) << runner.snapshot().failure.toStdString();
    ASSERT_TRUE(crawler.stop()) << "the killed crawler's port is still there";
    runner.run(5);
    ASSERT_TRUE(runner.waitForIdle(30000));
    EXPECT_TRUE(runner.snapshot().failure.contains("disconnected")) << runner.snapshot().failure.toStdString();
    const long long before = runner.snapshot().steps;
    // The robot comes back at the same path: running again goes on, without a new setup.
    ASSERT_TRUE(crawler.start());
    QElapsedTimer t;
    t.start();
    while (runner.snapshot().steps < before + 5 && t.elapsed() < 20000) {
        runner.run(5);
        ASSERT_TRUE(runner.waitForIdle(30000));
    }
    EXPECT_GE(runner.snapshot().steps, before + 5);
}

}  // namespace
}  // namespace crawlerlab::testing

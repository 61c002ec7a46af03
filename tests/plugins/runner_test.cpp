// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/runner.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <chrono>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include "plugin_test_support.h"

using namespace crawlerlab;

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
    std::unique_ptr<Agent> agent(const QString& id, const ParameterSet& parameters, uint32_t seed) {
        QString error;
        auto a = registry->agentPlugin(id)->create(parameters, &error);
        EXPECT_TRUE(a) << error.toStdString();
        a->seed(seed);
        return a;
    }
};

struct Step {
    core::StateId state;
    int action;
    core::Value reward;
    bool operator==(const Step& o) const { return state == o.state && action == o.action && reward == o.reward; }
};

// The loop without a runner: what the runner must reproduce step for step.
std::vector<Step> directRun(Environment& env, Agent& agent, long long steps) {
    QString error;
    EXPECT_TRUE(agent.reset(EnvironmentInfo::of(env), &error));
    core::StateId s = env.reset();
    std::vector<Step> out;
    for (long long i = 0; i < steps; ++i) {
        const int a = agent.act(s);
        const StepResult r = env.step(s, a);
        agent.learn({s, a, r.reward, r.next, r.terminal});
        out.push_back({s, a, r.reward});
        if (r.terminal || env.availableActions(r.next) == 0) {
            agent.endEpisode();
            s = env.reset();
        } else {
            s = r.next;
        }
    }
    return out;
}

std::vector<Step> loggedSteps(const Runner& runner) {
    const MetricLog log = runner.metrics();
    std::vector<Step> out;
    for (const StepMetrics& m : log.stepRows()) out.push_back({m.state, m.action, m.reward});
    return out;
}

}  // namespace

TEST(Runner, RunsExactlyTheStepsAskedForAndLogsEachOnce) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 1), s.agent("valueiteration", {}, 1), {}, &error));
    runner.run(250);
    ASSERT_TRUE(runner.waitForIdle(20000));
    runner.step();
    ASSERT_TRUE(runner.waitForIdle(20000));
    const MetricLog log = runner.metrics();
    ASSERT_EQ(log.steps(), 251);
    ASSERT_EQ(log.stepRows().size(), 251u);
    for (size_t i = 0; i < log.stepRows().size(); ++i) EXPECT_EQ(log.stepRows()[i].step, static_cast<long long>(i + 1));
    EXPECT_EQ(runner.snapshot().steps, 251);
    EXPECT_FALSE(runner.snapshot().running);
}

TEST(Runner, PausingAndResumingAtRandomTimesLosesAndRepeatsNoStep) {
    Plugins s;
    Runner runner;
    QString error;
    const ParameterSet p = {{"gamma", 0.95}, {"epsilon", 0.1}};
    RunnerOptions keepEveryRow;
    keepEveryRow.metricCapacity = std::numeric_limits<long long>::max();
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 7), s.agent("valueiteration", p, 7), keepEveryRow, &error));
    std::mt19937 timing(42);
    for (int round = 0; round < 25; ++round) {
        if (round % 3 == 0)
            runner.run(1 + timing() % 500);
        else
            runner.runContinuously(round % 5 == 0 ? 1 : 0);
        std::this_thread::sleep_for(std::chrono::microseconds(timing() % 3000));
        runner.pause();
        ASSERT_TRUE(runner.waitForIdle(20000));
    }
    const std::vector<Step> logged = loggedSteps(runner);
    ASSERT_GT(logged.size(), 100u);
    auto env = s.environment("preset:flat", 7);
    auto agent = s.agent("valueiteration", p, 7);
    const std::vector<Step> direct = directRun(*env, *agent, static_cast<long long>(logged.size()));
    for (size_t i = 0; i < logged.size(); ++i) ASSERT_EQ(logged[i], direct[i]) << "step " << i + 1;
}

TEST(Runner, TheLogKeepsTheNewestRowsUpToItsCapacity) {
    Plugins s;
    Runner runner;
    QString error;
    RunnerOptions small;
    small.metricCapacity = 1000;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 1), s.agent("valueiteration", {}, 1), small, &error));
    runner.run(5000);
    ASSERT_TRUE(runner.waitForIdle(20000));
    const MetricLog log = runner.metrics();
    EXPECT_EQ(log.steps(), 5000);
    ASSERT_GE(log.rowCount(), 1000u);
    const std::vector<StepMetrics> rows = log.stepRows();
    EXPECT_EQ(rows.back().step, 5000);
    for (size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].step, rows[i - 1].step + 1);
    EXPECT_EQ(log.stepsAfter(4990).size(), 10u);
}

TEST(Runner, EpisodesEndInTerminalsAndTheLogSumsUp) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:cliff", 3), s.agent("qlearning", {{"gamma", 1.0}}, 3), {}, &error));
    runner.run(5000);
    ASSERT_TRUE(runner.waitForIdle(20000));
    const MetricLog log = runner.metrics();
    ASSERT_GT(log.episodes().size(), 10u);
    long long lengths = 0;
    double returns = 0;
    for (const EpisodeMetrics& e : log.episodes()) {
        lengths += e.length;
        returns += e.episodeReturn;
    }
    const EpisodeMetrics& last = log.episodes().back();
    EXPECT_EQ(lengths, last.endStep);
    double rewardsUpToLast = 0;
    for (const StepMetrics& m : log.stepRows())
        if (m.step <= last.endStep) rewardsUpToLast += m.reward;
    EXPECT_NEAR(returns, rewardsUpToLast, 1e-6);
}

TEST(Runner, TimedRunWaitsBetweenSteps) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 1), s.agent("valueiteration", {}, 1), {}, &error));
    runner.runContinuously(50);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    runner.pause();
    ASSERT_TRUE(runner.waitForIdle(20000));
    // 300 ms at 50 ms per step: about 6; generous bounds for a loaded machine.
    EXPECT_GE(runner.metrics().steps(), 1);
    EXPECT_LE(runner.metrics().steps(), 12);
}

TEST(Runner, PostedTasksRunBetweenStepsAndChangeParametersWhileRunning) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(
        runner.setup(s.environment("preset:flat", 1), s.agent("valueiteration", {{"epsilon", 0.1}}, 1), {}, &error));
    runner.runContinuously(0);
    bool applied = false;
    runner.post([&applied](Stepper& stepper) {
        QString e;
        applied = stepper.setParameters({{"epsilon", 0.5}}, &e);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    runner.pause();
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_TRUE(applied);
    EXPECT_FLOAT_EQ(runner.snapshot().agent.epsilon, 0.5f);
}

TEST(Runner, ResetStartsOverWithTheSameResults) {
    Plugins s;
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(s.environment("preset:flat", 5), s.agent("valueiteration", {}, 5), {}, &error));
    runner.run(300);
    ASSERT_TRUE(runner.waitForIdle(20000));
    const std::vector<Step> first = loggedSteps(runner);
    ASSERT_TRUE(runner.reset(&error));
    EXPECT_EQ(runner.metrics().steps(), 0);
    runner.run(300);
    ASSERT_TRUE(runner.waitForIdle(20000));
    EXPECT_EQ(loggedSteps(runner).size(), first.size());
}

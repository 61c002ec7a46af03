// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The python agent plugin: parameters from a script, the agent's calls through the runner, and what a student's
// mistakes (an exception, a wrong type, an endless loop) look like. This binary starts Python itself before it
// loads the plugin (python_test_main.cpp), as a Python process that imported the crawlerlab module would have it.
#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QTemporaryDir>

#include "python_test_support.h"
#include "sdk/planning.h"
#include "sdk/world.h"

using namespace crawlerlab;
using namespace crawlerlab::testing;

namespace {

const ParameterDescription* find(const ParameterDescriptions& all, const char* key) {
    for (const ParameterDescription& d : all)
        if (d.key == QLatin1String(key)) return &d;
    return nullptr;
}

}  // namespace

TEST(PythonAgentPlugin, IsLoadedBesideTheOtherPluginsAndRunsPyFiles) {
    ASSERT_NE(plugins().agentPlugin("python"), nullptr);
    EXPECT_EQ(plugins().scriptAgentPluginFor("my_agent.py"), "python");
    EXPECT_EQ(plugins().scriptAgentPluginFor("libplugin.so"), "");
    EXPECT_EQ(plugins().scriptAgentPlugin("qlearning"), nullptr);
}

TEST(PythonAgentPlugin, TheScriptsParametersFollowThePluginsOwn) {
    QString error;
    const auto all = plugins().scriptAgentPlugin("python")->scriptParameters(agentFile("recorder_agent.py"), &error);
    ASSERT_TRUE(all) << error.toStdString();
    QStringList keys;
    for (const ParameterDescription& d : *all) keys << d.key;
    EXPECT_EQ(keys, QStringList({"file", "time_limit", "rate", "count", "greedy", "name", "variant"}));
    const ParameterDescription* rate = find(*all, "rate");
    EXPECT_EQ(rate->type, ParameterType::Real);
    EXPECT_EQ(rate->label, "Rate");
    EXPECT_EQ(rate->help, "a real in [0, 1]");
    EXPECT_EQ(rate->minimum.toDouble(), 0.0);
    EXPECT_EQ(rate->maximum.toDouble(), 1.0);
    const ParameterDescription* count = find(*all, "count");
    EXPECT_EQ(count->type, ParameterType::Integer);
    EXPECT_EQ(count->defaultValue.toLongLong(), 3);
    EXPECT_FALSE(count->minimum.isValid()) << "a default alone is unbounded";
    EXPECT_EQ(find(*all, "greedy")->type, ParameterType::Bool);
    EXPECT_EQ(find(*all, "name")->type, ParameterType::Text);
    EXPECT_EQ(find(*all, "variant")->type, ParameterType::Choice);
    EXPECT_EQ(find(*all, "variant")->choices, QStringList({"q", "sarsa"}));
}

TEST(PythonAgentPlugin, MistakesInAFileAreReportedWithWhatAndWhere) {
    const QTemporaryDir dir;
    const QString file = dir.filePath("student.py");
    const auto errorFor = [&](const QByteArray& text) {
        writeFile(file, text);
        QString error;
        EXPECT_FALSE(plugins().scriptAgentPlugin("python")->scriptParameters(file, &error));
        return error.toStdString();
    };
    const QByteArray methods =
        "    def act(self, s): return 0\n    def learn(self, *t): pass\n    def q(self): return []\n";
    EXPECT_EQ(errorFor("x = 1\n"), "student.py defines no class Agent (the class the python plugin runs)");
    EXPECT_EQ(errorFor("class Agent:\n    def act(self, s): return 0\n"),
              "student.py: class Agent has no method learn()");
    EXPECT_EQ(errorFor("class Agent:\n    def act(self, s): return 0\n    def learn(self, *t): pass\n"),
              "student.py: class Agent needs q(), or values() and policy(), for the views to show what it learned");
    EXPECT_EQ(errorFor("class Agent:\n    parameters = {'alpha': {'default': 0.5, 'maximum': 1}}\n" + methods),
              "student.py: Agent.parameters['alpha']: unknown key 'maximum' (expected default, min, max, label, help, "
              "choices, type)");
    EXPECT_EQ(errorFor("class Agent:\n    parameters = {'steps': [1]}\n" + methods),
              "student.py: Agent.parameters['steps']: the default [1] is a list; expected a bool, int, float or str");
    EXPECT_EQ(errorFor("class Agent:\n    parameters = {'alpha': {'default': 2.0, 'min': 0, 'max': 1}}\n" + methods),
              "student.py: Agent.parameters['alpha']: the default 2.0 is outside [min, max]");
    EXPECT_EQ(errorFor("class Agent:\n    parameters = {'file': 'x'}\n" + methods),
              "student.py: Agent.parameters['file']: 'file' is the python plugin's own parameter; choose another name");
    const std::string raised = errorFor("import no_such_module_anywhere\n");
    EXPECT_EQ(raised.substr(0, raised.find('\n')),
              "student.py, line 1, in <module>: ModuleNotFoundError: No module named 'no_such_module_anywhere'");
    const std::string surrogate = errorFor("raise ValueError('bad \\ud800 end')\n");
    EXPECT_EQ(surrogate.substr(0, surrogate.find('\n')),
              "student.py, line 1, in <module>: ValueError: bad \\ud800 end");
    const std::string syntax = errorFor("class Agent:\n    def act(self, s)\n        return 0\n");
    EXPECT_EQ(syntax.substr(0, syntax.find('\n')), "student.py, line 2: SyntaxError: expected ':'");
}

TEST(PythonAgent, ReceivesItsParametersItsInfoAndTheProcesssOwnInterpreter) {
    auto agent =
        pythonAgent(agentFile("recorder_agent.py"),
                    {{"rate", "0.5"}, {"count", "7"}, {"greedy", "true"}, {"name", "abc"}, {"variant", "sarsa"}}, 9);
    ASSERT_TRUE(agent);
    const RunSnapshot s = runThroughRunner(gridWorld("preset:flat"), std::move(agent), 10);
    ASSERT_TRUE(s.failure.isEmpty()) << s.failure.toStdString();
    // The marker 42 was put into builtins by this process's main(): the plugin used that interpreter.
    const std::vector<core::Value> told(s.agent.values.begin(), s.agent.values.begin() + 9);
    EXPECT_EQ(told, std::vector<core::Value>({0.5f, 7, 1, 3, 1, 5, 5, 9, 42}));
    EXPECT_EQ(s.agent.steps, 10);
    EXPECT_EQ(s.agent.bellmanResidual, 0.5f) << "learn()'s result is the residual";
    // Q(s, a) = s + a/10: the greedy action of each state is its last available one.
    const auto world = gridWorld("preset:flat");
    for (core::StateId state = 0; state < 25; ++state) {
        const core::ActionMask available = world->availableActions(state);
        int last = -1;
        for (int a = 0; a < 4; ++a)
            if (core::hasAction(available, a)) last = a;
        EXPECT_EQ(s.agent.policy[state], core::actionBit(last)) << "state " << state;
    }
}

TEST(PythonAgent, TheTemplateLearnsTheCliffsOptimalPathThroughTheRunner) {
    const RunSnapshot s =
        runThroughRunner(gridWorld("preset:cliff"),
                         pythonAgent(templateAgent(), {{"gamma", 1.0}, {"alpha", 0.5}, {"epsilon", 0.1}}), 0, 500);
    ASSERT_TRUE(s.failure.isEmpty()) << s.failure.toStdString();
    EXPECT_EQ(s.episodes, 500);
    // The optimal path, by the planner at γ = 1 (a second method): its value from the start is the return the
    // learned greedy path must collect, along the cliff's edge in 13 steps.
    const World cliff = *gridWorld("preset:cliff")->model();
    core::PlannerOptions options;
    options.gamma = 1;
    const PlanReport optimal = planWorld(cliff, options);
    const auto env = gridWorld("preset:cliff");
    core::StateId state = env->reset();
    double collected = 0;
    int steps = 0;
    while (steps < 100) {
        const int action = core::firstAction(s.agent.policy[state]);
        ASSERT_GE(action, 0) << "no greedy action in state " << state;
        const StepResult r = env->step(state, action);
        collected += r.reward;
        ++steps;
        ASSERT_NE(cliff.cells[r.next], core::CellKind::Cliff);
        if (r.terminal) break;
        state = r.next;
    }
    EXPECT_EQ(steps, 13);
    EXPECT_EQ(collected, optimal.values[cliff.start]);
    EXPECT_EQ(collected, -13.0);
}

TEST(PythonAgent, AnExceptionStopsTheRunWithTheFileAndLineAndTheRunnerGoesOn) {
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(gridWorld("preset:flat"), pythonAgent(agentFile("throwing_agent.py")), {}, &error));
    runner.run(100);
    runner.waitForIdle();
    const RunSnapshot s = runner.snapshot();
    const QStringList lines = s.failure.split('\n');
    EXPECT_EQ(lines.value(0).toStdString(),
              "after step 4: throwing_agent.py, line 20, in update: ZeroDivisionError: division by zero");
    EXPECT_TRUE(s.failure.contains("Traceback (most recent call last):")) << s.failure.toStdString();
    EXPECT_TRUE(s.failure.contains(QStringLiteral("throwing_agent.py\", line 17, in learn")))
        << s.failure.toStdString();
    EXPECT_EQ(s.steps, 4) << "the 5th learn() raised: that step was not taken";
    // Not fatal: the same runner takes another agent and learns.
    ASSERT_TRUE(runner.setup(gridWorld("preset:flat"), pythonAgent(agentFile("recorder_agent.py")), {}, &error));
    runner.run(50);
    runner.waitForIdle();
    EXPECT_TRUE(runner.snapshot().failure.isEmpty());
    EXPECT_EQ(runner.snapshot().steps, 50);
}

TEST(PythonAgent, WrongTypesStopTheRunNamingTheMethodsLineTheCallAndWhatCameBack) {
    const auto failureOf = [](const char* mistake) {
        const RunSnapshot s = runThroughRunner(
            gridWorld("preset:flat"), pythonAgent(agentFile("wrong_type_agent.py"), {{"mistake", mistake}}), 20);
        return s.failure.toStdString();
    };
    EXPECT_EQ(failureOf("act"),
              "in the first step: wrong_type_agent.py, line 13: Agent.act(0) returned 'up' (str); expected an action 0 "
              "(up), 1 "
              "(down), 2 (left) "
              "or 3 (right), or None when the state has none");
    EXPECT_EQ(failureOf("learn"),
              "in the first step: wrong_type_agent.py, line 16: Agent.learn(0, 1, 0, 5, False) returned [0.0] (list); "
              "expected "
              "None or a number "
              "(its TD error, charted as the residual)");
    EXPECT_EQ(
        failureOf("values"),
        "setup: before the first step: wrong_type_agent.py, line 19: Agent.values() returned 24 numbers; expected 25");
    EXPECT_EQ(failureOf("none"), "");
}

TEST(PythonAgent, AnEndlessLoopIsStoppedAtTheTimeLimitShowingWhereItWas) {
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(gridWorld("preset:flat"), pythonAgent(agentFile("slow_agent.py"), {{"time_limit", 0.2}}),
                             {}, &error));
    runner.run(100);
    runner.waitForIdle();
    const RunSnapshot s = runner.snapshot();
    const std::string first = s.failure.section('\n', 0, 0).toStdString();
    EXPECT_TRUE(
        QRegularExpression(
            QStringLiteral("^after step \\d+: slow_agent\\.py: Agent\\.act\\(\\d+\\) did not return within 0\\.2 s "
                           "\\(the python plugin's time_limit\\); it was stopped at "
                           "slow_agent\\.py, line 1[3-6], in act: CallTimeLimitExceeded$"))
            .match(QString::fromStdString(first))
            .hasMatch())
        << first;
    EXPECT_EQ(s.steps, 2) << "the third act() never returned";
    ASSERT_TRUE(runner.setup(gridWorld("preset:flat"), pythonAgent(agentFile("recorder_agent.py")), {}, &error));
    runner.run(20);
    runner.waitForIdle();
    EXPECT_EQ(runner.snapshot().steps, 20) << "the interpreter is free again";
}

TEST(PythonAgent, AnEditedFileIsPickedUpAtTheNextResetEvenWithinTheSameSecond) {
    const QTemporaryDir dir;
    const QString file = dir.filePath("edited.py");
    const QByteArray agent =
        "class Agent:\n"
        "    def __init__(self, info): self.info = info\n"
        "    def act(self, s): return self.info.actions(s)[0]\n"
        "    def learn(self, *t): pass\n"
        "    def values(self): return [V] * self.info.states\n"
        "    def policy(self): return [[] for s in range(self.info.states)]\n";
    writeFile(file, QByteArray(agent).replace("V", "1"));
    Runner runner;
    QString error;
    ASSERT_TRUE(runner.setup(gridWorld("preset:flat"), pythonAgent(file), {}, &error)) << error.toStdString();
    EXPECT_EQ(runner.snapshot().agent.values.at(0), 1.0f);
    writeFile(file, QByteArray(agent).replace("V", "2"));  // the same size, and most likely the same second
    ASSERT_TRUE(runner.reset(&error)) << error.toStdString();
    EXPECT_EQ(runner.snapshot().agent.values.at(0), 2.0f);
}

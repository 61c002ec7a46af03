// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers

// A Python agent's speed: the template's tabular Q-learning (templates/python-agent/) on the 5x5 crawler world
// (preset:flat), once as the python plugin's agent through sdk's Runner, as the GUI and `crawlerlab-cli learn` run
// it, and once in a plain Python loop over the crawlerlab module's environment with the same Agent class (the
// baseline: what a student's own Gymnasium-style script does). Targets: >= 100 000 steps/s through the runner,
// and the runner at most 20 % slower than the plain loop (a ratio of at least 1 / 1.2 = 0.83).
//
// The rates are of process CPU time: the runner works on its own thread while this one waits, and the build
// machines are shared, so wall time would measure the neighbours.
#include <benchmark/benchmark.h>

#pragma push_macro("slots")
#undef slots
#include <Python.h>
#pragma pop_macro("slots")

#include <string>

#include "sdk/plugin/registry.h"
#include "sdk/plugin/script_agent.h"
#include "sdk/runner/runner.h"

namespace {

using namespace crawlerlab;

const long long kStepsPerIteration = 20000;

// This process starts Python once, before the plugin is loaded; the plugin then shares the interpreter.
void ensurePython() {
    static bool started = [] {
        Py_InitializeEx(0);
        const std::string path = "import sys\nsys.path.insert(0, '" CRAWLERLAB_PYTHON_DIR "')\n";
        PyRun_SimpleString(path.c_str());
        (void)PyEval_SaveThread();
        return true;
    }();
    (void)started;
}

PluginRegistry& registry() {
    static PluginRegistry* r = [] {
        auto* registry = new PluginRegistry;
        registry->setSearchPaths({QStringLiteral(CRAWLERLAB_PLUGIN_DIR)});
        registry->scan();
        return registry;
    }();
    return *r;
}

void BM_PythonAgentThroughRunner(benchmark::State& state) {
    ensurePython();
    QString error;
    auto environment = registry().environmentPlugin("gridworld")->create({{"world", "preset:flat"}}, &error);
    auto agent = registry().agentPlugin("python")->create(
        {{scriptFileKey(), CRAWLERLAB_TEMPLATE}, {"alpha", 0.5}, {"gamma", 0.9}, {"epsilon", 0.1}}, &error);
    if (!environment || !agent) {
        state.SkipWithError(error.toStdString().c_str());
        return;
    }
    environment->seed(1);
    agent->seed(1);
    Runner runner;
    if (!runner.setup(std::move(environment), std::move(agent), RunnerOptions(), &error)) {
        state.SkipWithError(error.toStdString().c_str());
        return;
    }
    for (auto _ : state) {
        runner.run(kStepsPerIteration);
        runner.waitForIdle();
    }
    if (!runner.snapshot().failure.isEmpty()) state.SkipWithError(runner.snapshot().failure.toStdString().c_str());
    state.SetItemsProcessed(state.iterations() * kStepsPerIteration);
}

// The loop a student writes with crawlerlab.make(): act, env.step, learn, in Python.
const char* const kPlainLoop = R"(
import crawlerlab
_namespace = {}
exec(compile(open(TEMPLATE).read(), TEMPLATE, "exec"), _namespace)
_env = crawlerlab.make("preset:flat")
_state, _info = _env.reset(seed=1)
_agent = _namespace["Agent"](_env.agent_info(seed=1), alpha=0.5, gamma=0.9, epsilon=0.1)

def run(steps):
    global _state
    state, act, learn, step = _state, _agent.act, _agent.learn, _env.step
    for _ in range(steps):
        action = act(state)
        next_state, reward, terminated, truncated, info = step(action)
        learn(state, action, reward, next_state, terminated)
        if terminated or truncated:
            next_state, info = _env.reset()
        state = next_state
    _state = state
)";

void BM_PlainPythonLoopBaseline(benchmark::State& state) {
    ensurePython();
    const PyGILState_STATE gil = PyGILState_Ensure();
    PyObject* globals = PyDict_New();
    PyDict_SetItemString(globals, "__builtins__", PyEval_GetBuiltins());
    PyObject* file = PyUnicode_FromString(CRAWLERLAB_TEMPLATE);
    PyDict_SetItemString(globals, "TEMPLATE", file);
    Py_DECREF(file);
    PyObject* setup = PyRun_String(kPlainLoop, Py_file_input, globals, globals);
    PyObject* run = setup ? PyDict_GetItemString(globals, "run") : nullptr;
    if (!run) {
        PyErr_Print();
        state.SkipWithError("the plain loop did not start (is the crawlerlab module built?)");
    } else {
        PyObject* steps = PyLong_FromLongLong(kStepsPerIteration);
        for (auto _ : state) {
            PyObject* result = PyObject_CallOneArg(run, steps);
            if (!result) {
                PyErr_Print();
                state.SkipWithError("the plain loop raised");
                break;
            }
            Py_DECREF(result);
        }
        Py_DECREF(steps);
        state.SetItemsProcessed(state.iterations() * kStepsPerIteration);
    }
    Py_XDECREF(setup);
    Py_DECREF(globals);
    PyGILState_Release(gil);
}

BENCHMARK(BM_PlainPythonLoopBaseline)->MeasureProcessCPUTime();
BENCHMARK(BM_PythonAgentThroughRunner)->MeasureProcessCPUTime();

}  // namespace

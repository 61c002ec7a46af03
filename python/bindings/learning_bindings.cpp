// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Learning for Python: an agent plugin (an id, "sarsa", a plugin file or a Python agent's .py file, as
// `crawlerlab-cli learn --algorithm` takes them) on an environment, driven by the SDK's Runner on its own thread,
// as the CLI and the GUI drive it. The GIL is released while the runner works, so that a Python agent running on
// the runner's thread can take it for each of its calls.
#include <QJsonDocument>
#include <limits>

#include "bindings.h"
#include "sdk/planning.h"
#include "sdk/plugin/plugin_choice.h"
#include "sdk/plugin/registry.h"
#include "sdk/plugin/run_stopped.h"
#include "sdk/runner/runner.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {

// crawlerlab.RunStopped: a run that a plugin stopped (a Python agent's exception, an unavailable action, ...).
py::handle runStoppedType;

bool hasTerminal(const World* world) {
    if (!world) return false;
    for (core::CellKind k : world->cells)
        if (k == core::CellKind::Terminal) return true;
    return false;
}

std::unique_ptr<Agent> createAgent(const QString& algorithm, const py::dict& keywords) {
    const AgentChoice choice = agentChoice(registry(), algorithm);
    if (!choice.error.isEmpty()) raiseValueError(QStringLiteral("algorithm %1: %2").arg(algorithm, choice.error));
    if (!choice.plugin)
        raiseValueError(QStringLiteral("unknown algorithm \"%1\" (loaded: %2; see crawlerlab.plugins())")
                            .arg(algorithm, registry().agentIds().join(QStringLiteral(", "))));
    ParameterSet parameters = choice.parameters;
    const ParameterSet given = parameterSet(keywords);
    for (auto it = given.cbegin(); it != given.cend(); ++it) parameters.insert(it.key(), it.value());
    QString error;
    std::unique_ptr<Agent> agent = choice.plugin->create(parameters, &error);
    if (!agent) raiseValueError(QStringLiteral("algorithm %1: %2").arg(algorithm, error));
    return agent;
}

// Waits for the runner without the GIL, looking for Ctrl-C ten times a second: KeyboardInterrupt pauses the run.
void waitForRunner(Runner& runner) {
    for (;;) {
        bool idle;
        {
            const py::gil_scoped_release release;
            idle = runner.waitForIdle(100);
        }
        if (idle) return;
        if (PyErr_CheckSignals() != 0) {
            const py::gil_scoped_release release;
            runner.pause();
            runner.waitForIdle();
            throw py::error_already_set();
        }
    }
}

py::dict curves(const MetricLog& log) {
    std::vector<double> reward, movingAverage, epsilon, residual;
    std::vector<int> state, action;
    log.forEachStep([&](const StepMetrics& row) {
        state.push_back(row.state);
        action.push_back(row.action);
        reward.push_back(row.reward);
        movingAverage.push_back(row.movingAverage);
        epsilon.push_back(row.epsilon);
        residual.push_back(row.residual);
    });
    std::vector<double> returns;
    std::vector<long long> lengths;
    for (const EpisodeMetrics& e : log.episodes()) {
        returns.push_back(e.episodeReturn);
        lengths.push_back(e.length);
    }
    py::dict d;
    d["state"] = py::array(py::cast(state));
    d["action"] = py::array(py::cast(action));
    d["reward"] = py::array(py::cast(reward));
    d["moving_average"] = py::array(py::cast(movingAverage));
    d["epsilon"] = py::array(py::cast(epsilon));
    d["residual"] = py::array(py::cast(residual));
    d["episode_return"] = py::array(py::cast(returns));
    d["episode_length"] = py::array(py::cast(lengths));
    return d;
}

py::dict learn(const QString& spec, const py::dict& environmentParameters, const std::optional<QString>& worldJson,
               const QString& algorithm, const py::dict& agentParameters, std::optional<long long> steps,
               std::optional<long long> episodes, uint32_t seed, std::optional<long long> episodeStepLimit,
               int window) {
    if (steps && episodes) raiseValueError(QStringLiteral("give steps or episodes, not both"));
    if ((steps && *steps < 1) || (episodes && *episodes < 1))
        raiseValueError(QStringLiteral("steps and episodes must be at least 1"));
    if (window < 1) raiseValueError(QStringLiteral("window: must be at least 1"));
    std::unique_ptr<Environment> environment = createEnvironment(spec, environmentParameters, worldJson);
    std::unique_ptr<Agent> agent = createAgent(algorithm, agentParameters);
    environment->seed(seed);
    agent->seed(seed);
    const World* model = environment->model();
    const World world = model ? *model : World::blank(environment->rows(), environment->cols());
    RunnerOptions options;
    // As `crawlerlab-cli learn`: an episode of an episodic world is cut after 10000 steps; the crawler never ends.
    options.episodeStepLimit = episodeStepLimit ? *episodeStepLimit : hasTerminal(model) ? 10000 : 0;
    if (episodes && options.episodeStepLimit <= 0 && !hasTerminal(model))
        raiseValueError(QStringLiteral("%1 has no terminal cell, so its episodes never end: give steps, or an "
                                       "episode_step_limit")
                            .arg(spec));
    options.movingAverageWindow = window;
    options.metricCapacity = std::numeric_limits<long long>::max();  // every step, for the curves

    auto runner = std::make_unique<Runner>();
    QString error;
    // reset() runs on this thread: a Python agent's constructor takes the GIL this thread holds.
    if (!runner->setup(std::move(environment), std::move(agent), options, &error))
        raiseValueError(QStringLiteral("algorithm %1: %2").arg(algorithm, error));
    if (episodes)
        runner->runEpisodes(*episodes);
    else
        runner->run(steps ? *steps : 1000);
    waitForRunner(*runner);
    const RunSnapshot s = runner->snapshot();
    const MetricLog log = runner->metrics();
    {
        // The runner's thread ends, and a Python agent is let go (it takes the GIL for that), without the GIL.
        const py::gil_scoped_release release;
        runner.reset();
    }
    if (!s.failure.isEmpty()) {
        PyErr_SetString(runStoppedType.ptr(), s.failure.toUtf8().constData());
        throw py::error_already_set();
    }
    const CycleReport cycle = cycleOf(world, s.agent.policy.data(), world.start);
    QJsonObject o = policyJson(world, s.agent.values.data(), s.agent.policy.data(), cycle);
    o[QStringLiteral("steps")] = s.steps;
    o[QStringLiteral("episodes")] = s.episodes;
    o[QStringLiteral("total_reward")] = s.cumulative;
    py::dict result;
    result["json"] = QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
    result["has_model"] = model != nullptr;
    result["q"] = s.agent.q.empty() ? py::object(py::none()) : py::object(py::array(py::cast(s.agent.q)));
    result["curves"] = curves(log);
    return result;
}

}  // namespace

void bindLearning(py::module_& m) {
    runStoppedType = py::register_exception<RunStopped>(m, "RunStopped", PyExc_RuntimeError).ptr();
    m.def("learn", &learn, py::arg("spec"), py::arg("environment_parameters"), py::arg("world"), py::arg("algorithm"),
          py::arg("agent_parameters"), py::arg("steps"), py::arg("episodes"), py::arg("seed"),
          py::arg("episode_step_limit"), py::arg("window"),
          "Runs `algorithm` on the environment through the SDK's runner; the JSON of `crawlerlab-cli learn --json` "
          "and the step and episode curves.");
}

}  // namespace crawlerlab::python_module

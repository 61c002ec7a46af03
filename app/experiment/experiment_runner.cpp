// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The experiment's thread pool: each run steps its pair synchronously with the sdk's Stepper, the one step
// loop the Runner uses too (its thread and snapshot publishing would only cost time here), and measures the
// greedy cycle every cycle_interval steps.
#include "app/experiment/experiment_runner.h"

#include <QCoreApplication>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "sdk/planning.h"
#include "sdk/plugin/plugin_factory.h"
#include "sdk/runner/stepper.h"

namespace crawlerlab {

namespace {

// Reward averages are sums of floats: two gaits closer than this are the same gait.
const double kSameAverage = 1e-4;

bool episodic(const World& model) {
    for (core::CellKind k : model.cells)
        if (k == core::CellKind::Terminal) return true;
    return false;
}

// The first measurement from which `same` held until the end; -1 when it did not hold at the end.
long long settledFrom(const RunResult& r, const std::function<bool(size_t)>& same) {
    long long from = -1;
    for (size_t i = r.cycleSteps.size(); i-- > 0;) {
        if (!same(i)) break;
        from = r.cycleSteps[i];
    }
    return from;
}

// The world loader's creation is not documented as thread-safe; creating is cheap, learning is not.
std::mutex createMutex;

}  // namespace

bool ExperimentRunner::check(const ExperimentSpec& spec, QString* error, bool* pluginFault) const {
    if (pluginFault) *pluginFault = false;
    auto fail = [error](const QString& key, const QString& what) {
        if (error) *error = key + QStringLiteral(": ") + what;
        return false;
    };
    auto faultOfAPlugin = [&](const QString& key, const QString& what) {
        if (pluginFault) *pluginFault = true;
        return fail(key, what);
    };
    // A plugin that is there but did not load is named with its reason, never as unknown.
    auto notLoaded = [&](const QString& key, const QString& id) {
        return faultOfAPlugin(
            key, QCoreApplication::translate("crawlerlab::ExperimentRunner", "the plugin \"%1\" did not load: %2")
                     .arg(id, registry_.failureOf(id)));
    };
    // The environment of every value: the swept one's key names where it went wrong.
    std::vector<std::unique_ptr<Environment>> environments;
    const int environmentCount = spec.sweepsEnvironment() ? spec.valueCount() : 1;
    for (int v = 0; v < environmentCount; ++v) {
        const bool swept = spec.sweepsEnvironment();
        const QString where = swept ? QStringLiteral("sweep.values[%1]").arg(v) : QStringLiteral("environment");
        const QString id = spec.environmentFor(v);
        EnvironmentPlugin* envPlugin = registry_.environmentPlugin(id);
        if (!envPlugin && !registry_.failureOf(id).isEmpty())
            return notLoaded(swept && spec.sweepKey == QLatin1String("environment")
                                 ? where + QStringLiteral(".plugin")
                                 : QStringLiteral("environment.plugin"),
                             id);
        if (!envPlugin)
            return fail(swept && spec.sweepKey == QLatin1String("environment") ? where + QStringLiteral(".plugin")
                                                                               : QStringLiteral("environment.plugin"),
                        QStringLiteral("unknown environment \"%1\" (loaded: %2)")
                            .arg(id, registry_.environmentIds().join(", ")));
        if (spec.sweepKey.startsWith(QLatin1String("environment."))) {
            const QString key = spec.sweepKey.mid(int(qstrlen("environment.")));
            bool described = false;
            for (const ParameterDescription& d : envPlugin->parameters()) described = described || d.key == key;
            if (!described)
                return fail(QStringLiteral("sweep.parameter"),
                            QStringLiteral("the environment %1 has no parameter \"%2\"").arg(id, key));
        }
        QString why;
        std::unique_ptr<Environment> env = createEnvironment(*envPlugin, id, spec.environmentParametersFor(v), 1, &why);
        if (!env) return fail(swept ? where : QStringLiteral("environment.parameters"), why);
        // Counting episodes where none can end would never stop.
        const World* model = env->model();
        if (spec.episodes > 0 && model && !model->endsEpisodes())
            return fail(QStringLiteral("episodes"),
                        QCoreApplication::translate("crawlerlab::ExperimentRunner",
                                                    "the environment %1 has no terminal cell and no dead end, so an "
                                                    "episode never ends; give \"steps\"")
                            .arg(id));
        environments.push_back(std::move(env));
    }
    QString why;
    if (spec.seeds.empty()) return fail(QStringLiteral("seeds"), QStringLiteral("no seeds"));
    for (int v = 0; v < spec.valueCount(); ++v) {
        const bool sweptAlgorithm = spec.sweepKey == QLatin1String("algorithm");
        const QString key =
            spec.sweepKey.isEmpty() ? QStringLiteral("algorithm") : QStringLiteral("sweep.values[%1]").arg(v);
        AgentPlugin* plugin = registry_.agentPlugin(spec.algorithmFor(v));
        if (!plugin && !registry_.failureOf(spec.algorithmFor(v)).isEmpty())
            return notLoaded(sweptAlgorithm ? key : QStringLiteral("algorithm.plugin"), spec.algorithmFor(v));
        if (!plugin)
            return fail(sweptAlgorithm ? key : QStringLiteral("algorithm.plugin"),
                        QStringLiteral("unknown algorithm \"%1\" (loaded: %2)")
                            .arg(spec.algorithmFor(v), registry_.agentIds().join(", ")));
        if (!sweptAlgorithm && !spec.sweepKey.isEmpty() && !spec.sweepsEnvironment()) {
            bool described = false;
            for (const ParameterDescription& d : plugin->parameters()) described = described || d.key == spec.sweepKey;
            if (!described)
                return fail(
                    QStringLiteral("sweep.parameter"),
                    QStringLiteral("the algorithm %1 has no parameter \"%2\"").arg(spec.algorithm, spec.sweepKey));
        }
        if (!resolveParameters(plugin->parameters(), spec.algorithmParameters, &why))
            return fail(QStringLiteral("algorithm.parameters"), why);
        std::unique_ptr<Agent> agent =
            createAgent(*plugin, spec.algorithmFor(v), spec.algorithmParametersFor(v), 1, &why);
        if (!agent) return fail(key, why);
        // Whether the agent takes the environment: the run's own start, guarded (a reset that throws is named).
        Environment& env = *environments[spec.sweepsEnvironment() ? v : 0];
        Stepper stepper;
        stepper.attach(env, *agent, 0, {spec.algorithmFor(v), spec.environmentFor(v), QString()});
        AgentSnapshot snapshot;
        // The agent refusing the world is the file's mistake; a plugin failing at its start is no fault of the file,
        // and is put under the part of the file that chose the plugin the message names first (after "at the
        // start: "), so that a broken environment is not blamed on the algorithm.
        const QString environmentNamed =
            QStringLiteral(": ") + Stepper::pluginName(plugin_calls::Callee::Environment, spec.environmentFor(v)) +
            QLatin1Char(' ');
        const auto blamed = [&](const QString& failure) {
            const int environmentAt = failure.indexOf(environmentNamed);
            const int agentAt = failure.indexOf(
                QStringLiteral(": ") + Stepper::pluginName(plugin_calls::Callee::Agent, spec.algorithmFor(v)) + ' ');
            return environmentAt >= 0 && (agentAt < 0 || environmentAt < agentAt) ? QStringLiteral("environment")
                                                                                  : QStringLiteral("algorithm");
        };
        if (!stepper.begin(&why))
            return stepper.failure().isEmpty() ? fail(QStringLiteral("algorithm"), why)
                                               : faultOfAPlugin(blamed(why), why);
        if (!stepper.snapshot(snapshot)) return faultOfAPlugin(blamed(stepper.failure()), stepper.failure());
    }
    return true;
}

std::optional<ExperimentResults> ExperimentRunner::run(const ExperimentSpec& spec, const ExperimentOptions& options,
                                                       QString* error) {
    if (!check(spec, error, &pluginFaultAtTheStart_)) return std::nullopt;
    const auto started = std::chrono::steady_clock::now();
    cancelled_ = false;

    // The optimal gait per value: planWorld on the value's environment model with the value's own γ.
    std::vector<double> optimal(spec.valueCount(), 0);
    QString why;
    for (int v = 0; v < spec.valueCount(); ++v) {
        std::unique_ptr<Environment> env =
            createEnvironment(*registry_.environmentPlugin(spec.environmentFor(v)), spec.environmentFor(v),
                              spec.environmentParametersFor(v), 1, &why);
        if (!env || !env->model()) continue;
        AgentPlugin* plugin = registry_.agentPlugin(spec.algorithmFor(v));
        const ParameterSet p = *resolveParameters(plugin->parameters(), spec.algorithmParametersFor(v), &why);
        core::PlannerOptions planner;
        planner.gamma = static_cast<core::Value>(p.value(QStringLiteral("gamma"), 0.9).toDouble());
        const PlanReport plan = planWorld(*env->model(), planner);
        optimal[v] = plan.cycle.cycle.found ? plan.cycle.cycle.averageReward : 0;
    }

    ExperimentResults results;
    results.spec = spec;
    const int total = spec.runCount();
    const int seeds = static_cast<int>(spec.seeds.size());
    results.runs.resize(total);
    std::atomic<int> next{0};
    int done = 0;
    std::mutex progressMutex;
    auto worker = [&]() {
        for (int j = next++; j < total && !cancelled_; j = next++) {
            runOne(spec, optimal, j / seeds, spec.seeds[j % seeds], options.keepSnapshots, results.runs[j]);
            std::lock_guard<std::mutex> lock(progressMutex);
            ++done;
            if (options.progress) options.progress(done, total);
        }
    };
    const int threads = std::max(
        1,
        std::min(total, options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();  // the calling thread is one of the pool
    for (std::thread& t : pool) t.join();

    results.cancelled = cancelled_;
    summarise(results);
    results.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return results;
}

void ExperimentRunner::runOne(const ExperimentSpec& spec, const std::vector<double>& optimal, int valueIndex,
                              uint32_t seed, bool keepSnapshot, RunResult& out) {
    out.valueIndex = valueIndex;
    out.seed = seed;
    out.optimalAverage = optimal[valueIndex];
    std::unique_ptr<Environment> env;
    std::unique_ptr<Agent> agent;
    QString why;
    {
        std::lock_guard<std::mutex> lock(createMutex);
        env = createEnvironment(*registry_.environmentPlugin(spec.environmentFor(valueIndex)),
                                spec.environmentFor(valueIndex), spec.environmentParametersFor(valueIndex), seed, &why);
        if (env)
            agent = createAgent(*registry_.agentPlugin(spec.algorithmFor(valueIndex)), spec.algorithmFor(valueIndex),
                                spec.algorithmParametersFor(valueIndex), seed, &why);
    }
    if (!env || !agent) {
        out.failure = why;
        return;
    }
    const World* model = env->model();
    Stepper stepper;
    // Episodic worlds, and every run counted in episodes, cut an episode off at the limit: an episode that can
    // never end (an environment without a model, a terminal out of reach) still ends.
    const bool limited = spec.episodes > 0 || (model && episodic(*model));
    // The run as the experiment command names a stopped one, for a crash only a watching process can report.
    const QString run = QCoreApplication::translate("crawlerlab::ExperimentRunner", "%1, seed %2")
                            .arg(spec.valueLabel(valueIndex))
                            .arg(seed);
    stepper.attach(*env, *agent, limited ? spec.episodeStepLimit : 0,
                   {spec.algorithmFor(valueIndex), spec.environmentFor(valueIndex), run});
    if (!stepper.begin(&why)) {
        out.failure = why;
        return;
    }
    out.cols = env->cols();
    out.log = MetricLog(spec.window, std::numeric_limits<long long>::max());
    AgentSnapshot snap;
    auto measure = [&](long long step) {
        if (!stepper.snapshot(snap)) return false;
        const CycleReport c = model ? cycleOf(*model, snap.policy.data(), model->start) : CycleReport();
        out.cycleSteps.push_back(step);
        out.cycleAverages.push_back(c.cycle.found ? c.cycle.averageReward : 0);
        out.cycleLengths.push_back(c.cycle.found ? c.cycle.length : 0);
        return true;
    };
    const auto finished = [&] {
        return spec.steps > 0 ? out.log.steps() >= spec.steps
                              : static_cast<long long>(out.log.episodes().size()) >= spec.episodes;
    };
    bool measured = measure(0);
    while (measured && !finished()) {
        const StepReport report = stepper.step(out.log);
        if (report.status == StepReport::Status::Failed) break;
        if (report.status == StepReport::Status::Learned && out.log.steps() % spec.cycleInterval == 0) {
            measured = measure(out.log.steps());
            if (cancelled_) {
                out.failure = QCoreApplication::translate("crawlerlab::ExperimentRunner", "cancelled");
                return;
            }
        }
    }
    if (!stepper.failure().isEmpty()) {
        out.failure = stepper.failure();
        return;
    }
    const long long step = out.log.steps();
    if (out.cycleSteps.back() != step && !measure(step)) {
        out.failure = stepper.failure();
        return;
    }
    out.finalAverage = out.cycleAverages.back();
    out.finalCycleLength = out.cycleLengths.back();
    out.stepsToOptimal =
        settledFrom(out, [&](size_t i) { return std::abs(out.cycleAverages[i] - out.optimalAverage) < kSameAverage; });
    out.stepsToFinal = settledFrom(out, [&](size_t i) {
        return std::abs(out.cycleAverages[i] - out.finalAverage) < kSameAverage &&
               out.cycleLengths[i] == out.finalCycleLength;
    });
    if (keepSnapshot && !stepper.snapshot(out.finalSnapshot)) out.failure = stepper.failure();
}

}  // namespace crawlerlab

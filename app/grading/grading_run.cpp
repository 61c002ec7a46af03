// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "grading_run.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <limits>

#include "sdk/gridworld/grid_world_environment.h"
#include "sdk/plugin/plugin_choice.h"
#include "sdk/plugin/plugin_factory.h"
#include "sdk/plugin/script_agent.h"
#include "sdk/runner/stepper.h"
#include "sdk/world_file.h"

namespace crawlerlab::grading {

namespace {

// JSON has no NaN or infinity: an infinite value (a float agent's overflow) travels as "inf" or "-inf" so that the
// report can say so, and NaN as null.
QJsonValue number(double v) {
    if (std::isinf(v)) return QJsonValue(v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf"));
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonArray numbers(const std::vector<double>& values) {
    QJsonArray a;
    for (double v : values) a.append(number(v));
    return a;
}

std::vector<double> numbersFrom(const QJsonValue& v) {
    std::vector<double> out;
    for (const QJsonValue& x : v.toArray()) {
        if (x.isDouble())
            out.push_back(x.toDouble());
        else if (x.toString() == QLatin1String("inf") || x.toString() == QLatin1String("-inf"))
            out.push_back(x.toString().startsWith(QLatin1Char('-')) ? -HUGE_VAL : HUGE_VAL);
        else
            out.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    return out;
}

// FNV-1a over the run's moves: two runs that take the same moves have the same digest.
struct Digest {
    quint64 hash = 14695981039346656037ull;
    void add(long long x) {
        for (int i = 0; i < 8; ++i) {
            hash ^= static_cast<quint64>(x >> (8 * i)) & 0xff;
            hash *= 1099511628211ull;
        }
    }
};

// The grid world without its model: what a learning agent may know is its actions, and what its steps show it.
class ModelFreeGridWorld : public GridWorldEnvironment {
public:
    using GridWorldEnvironment::GridWorldEnvironment;
    const World* model() const override { return nullptr; }
};

RunResult runOne(const WorkerJob& job, AgentPlugin& plugin, const AgentChoice& choice, const ParameterSet& parameters,
                 const RunRequest& request) {
    RunResult r;
    QString error;
    std::unique_ptr<Agent> agent = createAgent(plugin, choice.id, parameters, request.seed, &error);
    if (!agent) {
        r.failure = error;
        return r;
    }
    const std::unique_ptr<GridWorldEnvironment> world = job.hideModel
                                                            ? std::make_unique<ModelFreeGridWorld>(job.world)
                                                            : std::make_unique<GridWorldEnvironment>(job.world);
    GridWorldEnvironment& environment = *world;
    environment.seed(request.seed);
    Stepper stepper;
    stepper.attach(environment, *agent, job.episodeStepLimit, {choice.id, QString(), QString()});
    MetricLog log(50, 1000);  // the rows are not read; a small log keeps a long run's memory flat
    if (!stepper.begin(&error)) {
        r.failure = stepper.failure().isEmpty() ? error : stepper.failure();
        return r;
    }
    Digest digest;
    while ((request.steps > 0 && r.steps < request.steps) || (request.episodes > 0 && r.episodes < request.episodes)) {
        const StepReport step = stepper.step(log);
        if (step.status == StepReport::Status::Failed) {
            r.failure = stepper.failure();
            return r;
        }
        if (step.status == StepReport::Status::Learned) {
            ++r.steps;
            r.totalReward += step.transition.reward;
            digest.add(step.transition.state);
            digest.add(step.transition.action);
            digest.add(step.transition.next);
        }
        if (step.episodeEnded) ++r.episodes;
    }
    AgentSnapshot snapshot;
    if (!stepper.snapshot(snapshot)) {
        r.failure = stepper.failure();
        return r;
    }
    r.values.assign(snapshot.values.begin(), snapshot.values.end());
    for (core::ActionMask m : snapshot.policy) r.policy.push_back(m);
    r.q.assign(snapshot.q.begin(), snapshot.q.end());
    r.actionsDigest = QString::number(digest.hash, 16);
    return r;
}

}  // namespace

QByteArray jobToJson(const WorkerJob& job) {
    QJsonObject o;
    o["world"] = QJsonDocument::fromJson(worldToJson(job.world)).object();
    o["algorithm"] = job.algorithm;
    o["parameters"] = QJsonObject::fromVariantMap(job.parameters);
    QJsonArray runs;
    for (const RunRequest& r : job.runs)
        runs.append(QJsonObject{{"seed", static_cast<double>(r.seed)},
                                {"steps", static_cast<double>(r.steps)},
                                {"episodes", static_cast<double>(r.episodes)}});
    o["runs"] = runs;
    o["episode_step_limit"] = static_cast<double>(job.episodeStepLimit);
    o["hide_model"] = job.hideModel;
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

std::optional<WorkerJob> jobFromJson(const QByteArray& json, QString* error) {
    const QJsonObject o = QJsonDocument::fromJson(json).object();
    std::optional<World> world =
        parseWorld(QJsonDocument(o.value("world").toObject()).toJson(), QStringLiteral("job"), error);
    if (!world) return std::nullopt;
    WorkerJob job;
    job.world = std::move(*world);
    job.algorithm = o.value("algorithm").toString();
    job.parameters = o.value("parameters").toObject().toVariantMap();
    for (const QJsonValue& v : o.value("runs").toArray()) {
        const QJsonObject r = v.toObject();
        job.runs.push_back({static_cast<uint32_t>(r.value("seed").toDouble()),
                            static_cast<long long>(r.value("steps").toDouble()),
                            static_cast<long long>(r.value("episodes").toDouble())});
    }
    job.episodeStepLimit = static_cast<long long>(o.value("episode_step_limit").toDouble());
    job.hideModel = o.value("hide_model").toBool(true);
    return job;
}

QByteArray resultsToJson(const std::vector<RunResult>& runs, const QString& setupError) {
    QJsonArray list;
    for (const RunResult& r : runs) {
        QJsonArray policy;
        for (int m : r.policy) policy.append(m);
        list.append(
            QJsonObject{{"failure", r.failure},
                        {"values", numbers(r.values)},
                        {"policy", policy},
                        {"q", numbers(r.q)},
                        {"steps", static_cast<double>(r.steps)},
                        {"episodes", static_cast<double>(r.episodes)},
                        {"total_reward", std::isfinite(r.totalReward) ? QJsonValue(r.totalReward) : QJsonValue()},
                        {"actions", r.actionsDigest}});
    }
    return QJsonDocument(QJsonObject{{"setup_error", setupError}, {"runs", list}}).toJson(QJsonDocument::Compact);
}

bool resultsFromJson(const QByteArray& json, std::vector<RunResult>* runs, QString* setupError) {
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject()) return false;
    const QJsonObject o = doc.object();
    *setupError = o.value("setup_error").toString();
    runs->clear();
    for (const QJsonValue& v : o.value("runs").toArray()) {
        const QJsonObject x = v.toObject();
        RunResult r;
        r.failure = x.value("failure").toString();
        r.values = numbersFrom(x.value("values"));
        for (const QJsonValue& m : x.value("policy").toArray()) r.policy.push_back(m.toInt());
        r.q = numbersFrom(x.value("q"));
        r.steps = static_cast<long long>(x.value("steps").toDouble());
        r.episodes = static_cast<long long>(x.value("episodes").toDouble());
        r.totalReward = x.value("total_reward").toDouble(std::numeric_limits<double>::quiet_NaN());
        r.actionsDigest = x.value("actions").toString();
        runs->push_back(std::move(r));
    }
    return true;
}

std::vector<RunResult> runJob(const WorkerJob& job, QString* setupError, const std::function<void()>& loaded) {
    PluginRegistry registry;
    registry.scan();
    const AgentChoice choice = agentChoice(registry, job.algorithm);
    if (!choice.error.isEmpty() || !choice.plugin) {
        *setupError = choice.error.isEmpty()
                          ? QCoreApplication::translate("Grading", "%1 is not an agent plugin or an agent script")
                                .arg(job.algorithm)
                          : choice.error;
        return {};
    }
    if (loaded) loaded();
    ParameterSet parameters = choice.parameters;
    // A script's parameters follow its plugin's own (the python plugin's file and time_limit), which the student
    // did not write: the list names the student's.
    QStringList pluginOwn;
    if (choice.parameters.contains(QLatin1String(scriptFileKey())))
        for (const ParameterDescription& d : choice.plugin->parameters()) pluginOwn << d.key;
    for (auto it = job.parameters.cbegin(); it != job.parameters.cend(); ++it) {
        bool described = false;
        QStringList keys;
        for (const ParameterDescription& d : choice.descriptions) {
            described = described || d.key == it.key();
            if (!pluginOwn.contains(d.key)) keys << d.key;
        }
        if (!described) {
            *setupError = keys.isEmpty()
                              ? QCoreApplication::translate("Grading", "the agent has no parameter %1 (it has none)")
                                    .arg(it.key())
                              : QCoreApplication::translate("Grading", "the agent has no parameter %1 (it has: %2)")
                                    .arg(it.key(), keys.join(QStringLiteral(", ")));
            return {};
        }
        parameters[it.key()] = it.value();
    }
    std::vector<RunResult> results;
    for (const RunRequest& request : job.runs)
        results.push_back(runOne(job, *choice.plugin, choice, parameters, request));
    return results;
}

}  // namespace crawlerlab::grading

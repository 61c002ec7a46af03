// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// parseExperiment(): the experiment file format (docs/experiments.md). Unknown keys are errors, as in
// world files: a misspelt "seed" would otherwise silently run the default.
#include "app/experiment/experiment_spec.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>

#include "sdk/input_file.h"
#include "sdk/json_duplicate_keys.h"

namespace crawlerlab {

const QStringList kKnownMetrics = {QStringLiteral("steps_to_optimal"), QStringLiteral("reached_optimal"),
                                   QStringLiteral("final_average_reward"), QStringLiteral("steps_to_final"),
                                   QStringLiteral("final_moving_average")};

namespace {

const int kMaxSeeds = 100000;
// Experiment files are a page of JSON; anything this large is not one.
const qint64 kMaxFileSize = 16 * 1024 * 1024;
const int kMaxValues = 1000;

QString describe(const QJsonValue& v) {
    if (v.isString()) return QStringLiteral("\"%1\"").arg(v.toString());
    if (v.isDouble()) return QString::number(v.toDouble());
    if (v.isBool()) return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isNull()) return QStringLiteral("null");
    if (v.isArray()) return QCoreApplication::translate("ExperimentSpec", "a list");
    if (v.isObject()) return QCoreApplication::translate("ExperimentSpec", "an object");
    return QStringLiteral("nothing");
}

// What the results call a swept environment value: a world file by its name, without folder and suffix.
QString labelOf(const QString& value) {
    if (!value.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) return value;
    QString name = QFileInfo(value).fileName();
    for (const char* suffix : {".world.json", ".json"})
        if (name.endsWith(QLatin1String(suffix), Qt::CaseInsensitive)) return name.chopped(int(qstrlen(suffix)));
    return name;
}

// A relative world file path, read from `dir` when the file is there (else left for the working folder).
void resolvePaths(ParameterSet& parameters, const QDir& dir) {
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
        const QString text = it.value().toString();
        if (it.value().typeId() != QMetaType::QString || !text.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ||
            text.startsWith(QLatin1String("preset:")) || QFileInfo(text).isAbsolute())
            continue;
        if (QFileInfo::exists(dir.filePath(text))) it.value() = QDir::cleanPath(dir.absoluteFilePath(text));
    }
}

struct Parser {
    QString error;
    bool fail(const QString& key, const QString& what) {
        error = key + QStringLiteral(": ") + what;
        return false;
    }
    bool onlyKeys(const QJsonObject& o, const QStringList& keys, const QString& where) {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!keys.contains(it.key()))
                return fail(where.isEmpty() ? it.key() : where + '.' + it.key(),
                            QCoreApplication::translate("ExperimentSpec", "unknown key (expected one of %1)")
                                .arg(keys.join(QStringLiteral(", "))));
        return true;
    }
    bool integer(const QJsonObject& o, const QString& key, long long min, long long max, long long& into) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined()) return true;
        const double d = v.toDouble(-1);
        if (!v.isDouble() || d != static_cast<double>(static_cast<long long>(d)) || d < min || d > max)
            return fail(key, QCoreApplication::translate("ExperimentSpec", "expected an integer in [%1, %2], got %3")
                                 .arg(min)
                                 .arg(max)
                                 .arg(describe(v)));
        into = static_cast<long long>(d);
        return true;
    }
    // {"plugin": ID, "parameters": {...}}
    bool plugin(const QJsonObject& root, const QString& key, QString& id, ParameterSet& parameters) {
        const QJsonValue v = root.value(key);
        if (v.isUndefined())
            return fail(key, QCoreApplication::translate("ExperimentSpec",
                                                         "missing (expected {\"plugin\": ID, \"parameters\": {...}})"));
        if (!v.isObject())
            return fail(key, QCoreApplication::translate("ExperimentSpec", "expected an object, got ") + describe(v));
        const QJsonObject o = v.toObject();
        if (!onlyKeys(o, {QStringLiteral("plugin"), QStringLiteral("parameters")}, key)) return false;
        const QJsonValue p = o.value(QLatin1String("plugin"));
        if (!p.isUndefined() && (!p.isString() || p.toString().isEmpty()))
            return fail(key + QStringLiteral(".plugin"),
                        QCoreApplication::translate("ExperimentSpec", "expected a plugin id, got ") + describe(p));
        if (p.isString()) id = p.toString();
        const QJsonValue ps = o.value(QLatin1String("parameters"));
        if (ps.isUndefined()) return true;
        if (!ps.isObject())
            return fail(key + QStringLiteral(".parameters"),
                        QCoreApplication::translate("ExperimentSpec", "expected an object, got ") + describe(ps));
        parameters = ps.toObject().toVariantMap();
        return true;
    }
    bool seeds(const QJsonObject& root, std::vector<uint32_t>& into) {
        const QJsonValue v = root.value(QLatin1String("seeds"));
        const QString expected =
            QCoreApplication::translate("ExperimentSpec", "expected a positive integer or a list of integers, got ");
        if (v.isUndefined())
            return fail(QStringLiteral("seeds"),
                        QCoreApplication::translate("ExperimentSpec", "missing (e.g. 30, or [1, 2, 3])"));
        if (v.isDouble()) {
            const double n = v.toDouble();
            if (n < 1 || n > kMaxSeeds || n != static_cast<int>(n))
                return fail(QStringLiteral("seeds"), expected + describe(v));
            for (int s = 1; s <= static_cast<int>(n); ++s) into.push_back(static_cast<uint32_t>(s));
            return true;
        }
        if (!v.isArray() || v.toArray().isEmpty()) return fail(QStringLiteral("seeds"), expected + describe(v));
        const QJsonArray list = v.toArray();
        for (int i = 0; i < list.size(); ++i) {
            const double s = list[i].toDouble(-1);
            if (!list[i].isDouble() || s < 0 || s > 4294967295.0 || s != static_cast<double>(static_cast<uint32_t>(s)))
                return fail(
                    QStringLiteral("seeds[%1]").arg(i),
                    QCoreApplication::translate("ExperimentSpec", "expected an integer in [0, 4294967295], got ") +
                        describe(list[i]));
            // The same seed twice is the same run twice: it would count as two independent samples.
            const auto seed = static_cast<uint32_t>(s);
            const auto earlier = std::find(into.begin(), into.end(), seed);
            if (earlier != into.end())
                return fail(QStringLiteral("seeds[%1]").arg(i),
                            QCoreApplication::translate("ExperimentSpec",
                                                        "%1 is listed twice (also seeds[%2]): the "
                                                        "same seed gives the same run")
                                .arg(seed)
                                .arg(earlier - into.begin()));
            into.push_back(seed);
        }
        return true;
    }
    bool sweep(const QJsonObject& root, ExperimentSpec& spec) {
        const QJsonValue v = root.value(QLatin1String("sweep"));
        if (v.isUndefined() || v.isNull()) return true;
        if (!v.isObject())
            return fail(QStringLiteral("sweep"),
                        QCoreApplication::translate("ExperimentSpec", "expected an object, got ") + describe(v));
        const QJsonObject o = v.toObject();
        if (!onlyKeys(o, {QStringLiteral("parameter"), QStringLiteral("values")}, QStringLiteral("sweep")))
            return false;
        const QJsonValue key = o.value(QLatin1String("parameter"));
        if (!key.isString() || key.toString().isEmpty() || key.toString() == QLatin1String("environment."))
            return fail(QStringLiteral("sweep.parameter"),
                        QCoreApplication::translate("ExperimentSpec",
                                                    "expected a parameter name (gamma, epsilon, alpha, ...), "
                                                    "\"algorithm\", \"environment\" or \"environment.KEY\", got ") +
                            describe(key));
        const QJsonValue values = o.value(QLatin1String("values"));
        if (!values.isArray() || values.toArray().isEmpty() || values.toArray().size() > kMaxValues)
            return fail(QStringLiteral("sweep.values"),
                        QCoreApplication::translate("ExperimentSpec", "expected a list of 1 to %1 values, got ")
                                .arg(kMaxValues) +
                            describe(values));
        spec.sweepKey = key.toString();
        const QJsonArray list = values.toArray();
        if (spec.sweepKey == QLatin1String("environment")) return environments(list, spec);
        const bool environmentKey = spec.sweepKey.startsWith(QLatin1String("environment."));
        for (int i = 0; i < list.size(); ++i) {
            const bool ok = spec.sweepKey == QLatin1String("algorithm")
                                ? list[i].isString()
                                : (list[i].isDouble() || list[i].isString() || list[i].isBool());
            if (!ok)
                return fail(QStringLiteral("sweep.values[%1]").arg(i),
                            (spec.sweepKey == QLatin1String("algorithm")
                                 ? QCoreApplication::translate("ExperimentSpec", "expected a plugin id, got ")
                                 : QCoreApplication::translate("ExperimentSpec", "expected a value, got ")) +
                                describe(list[i]));
            if (spec.sweepValues.contains(list[i].toVariant()))
                return fail(QStringLiteral("sweep.values[%1]").arg(i),
                            QCoreApplication::translate("ExperimentSpec", "%1 is listed twice").arg(describe(list[i])));
            spec.sweepValues.append(list[i].toVariant());
            if (environmentKey) {
                const QString label = labelOf(list[i].toVariant().toString());
                if (spec.sweepLabels.contains(label))
                    return fail(QStringLiteral("sweep.values[%1]").arg(i),
                                QStringLiteral("two values are both called \"%1\"").arg(label));
                spec.sweepLabels.append(label);
            }
        }
        return true;
    }
    // "environment": [{"label": ..., "plugin": ID, "parameters": {...}}, ...]
    bool environments(const QJsonArray& list, ExperimentSpec& spec) {
        for (int i = 0; i < list.size(); ++i) {
            const QString key = QStringLiteral("sweep.values[%1]").arg(i);
            if (!list[i].isObject())
                return fail(key, QStringLiteral("expected {\"label\": NAME, \"plugin\": ID, \"parameters\": {...}}, "
                                                "got ") +
                                     describe(list[i]));
            const QJsonObject o = list[i].toObject();
            if (!onlyKeys(o, {QStringLiteral("label"), QStringLiteral("plugin"), QStringLiteral("parameters")}, key))
                return false;
            EnvironmentChoice choice;
            QJsonObject pluginPart = o;
            pluginPart.remove(QStringLiteral("label"));
            if (!plugin(QJsonObject{{key, pluginPart}}, key, choice.plugin, choice.parameters)) return false;
            if (choice.plugin.isEmpty())
                return fail(key + QStringLiteral(".plugin"), QStringLiteral("missing (an environment plugin id)"));
            const QJsonValue label = o.value(QLatin1String("label"));
            if (!label.isUndefined() && (!label.isString() || label.toString().isEmpty()))
                return fail(key + QStringLiteral(".label"), QStringLiteral("expected a name, got ") + describe(label));
            choice.label = label.isString() ? label.toString() : choice.plugin;
            if (spec.sweepValues.contains(choice.label))
                return fail(
                    key + QStringLiteral(".label"),
                    QStringLiteral("\"%1\" is used twice (give each environment its own \"label\")").arg(choice.label));
            spec.sweepValues.append(choice.label);
            spec.sweepEnvironments.push_back(choice);
        }
        return true;
    }
    bool metrics(const QJsonObject& root, QStringList& into) {
        const QJsonValue v = root.value(QLatin1String("metrics"));
        if (v.isUndefined()) {
            into = kKnownMetrics;
            return true;
        }
        if (!v.isArray())
            return fail(QStringLiteral("metrics"),
                        QCoreApplication::translate("ExperimentSpec", "expected a list of names, got ") + describe(v));
        const QJsonArray list = v.toArray();
        for (int i = 0; i < list.size(); ++i) {
            if (!kKnownMetrics.contains(list[i].toString()))
                return fail(QStringLiteral("metrics[%1]").arg(i),
                            QCoreApplication::translate("ExperimentSpec", "unknown metric %1 (expected one of %2)")
                                .arg(describe(list[i]), kKnownMetrics.join(QStringLiteral(", "))));
            into.append(list[i].toString());
        }
        return true;
    }
};

}  // namespace

QString ExperimentSpec::valueLabel(int index) const {
    if (sweepKey.isEmpty()) return algorithm;
    if (index < sweepLabels.size()) return sweepLabels[index];
    return sweepValues.value(index).toString();
}

bool ExperimentSpec::sweepsEnvironment() const {
    return sweepKey == QLatin1String("environment") || sweepKey.startsWith(QLatin1String("environment."));
}

QString ExperimentSpec::environmentFor(int index) const {
    if (sweepKey == QLatin1String("environment") && static_cast<size_t>(index) < sweepEnvironments.size())
        return sweepEnvironments[index].plugin;
    return environment;
}

ParameterSet ExperimentSpec::environmentParametersFor(int index) const {
    if (sweepKey == QLatin1String("environment") && static_cast<size_t>(index) < sweepEnvironments.size())
        return sweepEnvironments[index].parameters;
    ParameterSet p = environmentParameters;
    if (sweepKey.startsWith(QLatin1String("environment.")))
        p[sweepKey.mid(int(qstrlen("environment.")))] = sweepValues.value(index);
    return p;
}

QString ExperimentSpec::algorithmFor(int index) const {
    return sweepKey == QLatin1String("algorithm") ? sweepValues.value(index).toString() : algorithm;
}

ParameterSet ExperimentSpec::algorithmParametersFor(int index) const {
    ParameterSet p = algorithmParameters;
    if (!sweepKey.isEmpty() && sweepKey != QLatin1String("algorithm") && !sweepsEnvironment())
        p[sweepKey] = sweepValues.value(index);
    return p;
}

std::optional<ExperimentSpec> parseExperiment(const QByteArray& json, QString* error, const QString& source) {
    const QString prefix = source.isEmpty() ? QString() : source + QStringLiteral(": ");
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject()) {
        if (error)
            *error =
                prefix + (doc.isNull()
                              ? QCoreApplication::translate("ExperimentSpec", "not JSON (%1 at offset %2)")
                                    .arg(parseError.errorString())
                                    .arg(parseError.offset)
                              : QCoreApplication::translate("ExperimentSpec", "expected a JSON object at the top"));
        return std::nullopt;
    }
    if (const QString repeated = firstDuplicateKey(json); !repeated.isEmpty()) {
        // QJsonDocument kept the last of the two without a word; a repeated key is as suspect as an unknown one.
        if (error)
            *error =
                prefix + repeated + QStringLiteral(": ") +
                QCoreApplication::translate("ExperimentSpec", "the key appears twice (a key may be given only once)");
        return std::nullopt;
    }
    const QJsonObject root = doc.object();
    Parser p;
    ExperimentSpec spec;
    spec.name = root.value(QLatin1String("name")).toString(QFileInfo(source).baseName());
    spec.description = root.value(QLatin1String("description")).toString();
    long long window = spec.window, interval = spec.cycleInterval;
    const bool ok =
        p.onlyKeys(root,
                   {QStringLiteral("name"), QStringLiteral("description"), QStringLiteral("environment"),
                    QStringLiteral("algorithm"), QStringLiteral("steps"), QStringLiteral("episodes"),
                    QStringLiteral("episode_step_limit"), QStringLiteral("seeds"), QStringLiteral("sweep"),
                    QStringLiteral("window"), QStringLiteral("cycle_interval"), QStringLiteral("metrics")},
                   QString()) &&
        p.plugin(root, QStringLiteral("environment"), spec.environment, spec.environmentParameters) &&
        p.plugin(root, QStringLiteral("algorithm"), spec.algorithm, spec.algorithmParameters) &&
        p.integer(root, QStringLiteral("steps"), 1, 100000000LL, spec.steps) &&
        p.integer(root, QStringLiteral("episodes"), 1, 10000000LL, spec.episodes) &&
        p.integer(root, QStringLiteral("episode_step_limit"), 1, 100000000LL, spec.episodeStepLimit) &&
        p.integer(root, QStringLiteral("window"), 1, 1000000, window) &&
        p.integer(root, QStringLiteral("cycle_interval"), 1, 1000000, interval) && p.seeds(root, spec.seeds) &&
        p.sweep(root, spec) && p.metrics(root, spec.metrics) &&
        (spec.steps == 0 || spec.episodes == 0 ||
         p.fail(QStringLiteral("episodes"),
                QCoreApplication::translate("ExperimentSpec", "give \"steps\" or \"episodes\", not both"))) &&
        (spec.steps > 0 || spec.episodes > 0 ||
         p.fail(QStringLiteral("steps"),
                QCoreApplication::translate("ExperimentSpec", "missing (give \"steps\" or \"episodes\")")));
    if (!ok) {
        if (error) *error = prefix + p.error;
        return std::nullopt;
    }
    spec.window = static_cast<int>(window);
    spec.cycleInterval = static_cast<int>(interval);
    return spec;
}

std::optional<ExperimentSpec> loadExperiment(const QString& path, QString* error) {
    QString reason;
    const std::optional<QByteArray> text = readInputFile(path, kMaxFileSize, &reason);
    if (!text) {
        if (error) *error = path + QStringLiteral(": ") + reason;
        return std::nullopt;
    }
    std::optional<ExperimentSpec> spec = parseExperiment(*text, error, path);
    if (!spec) return spec;
    const QDir dir = QFileInfo(path).absoluteDir();
    resolvePaths(spec->environmentParameters, dir);
    for (EnvironmentChoice& choice : spec->sweepEnvironments) resolvePaths(choice.parameters, dir);
    if (spec->sweepKey.startsWith(QLatin1String("environment."))) {
        ParameterSet values;
        for (int i = 0; i < spec->sweepValues.size(); ++i) values[QString::number(i)] = spec->sweepValues[i];
        resolvePaths(values, dir);
        for (int i = 0; i < spec->sweepValues.size(); ++i) spec->sweepValues[i] = values[QString::number(i)];
    }
    return spec;
}

}  // namespace crawlerlab

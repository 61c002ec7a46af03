// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/session/session_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <limits>

#include "sdk/atomic_save.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
const char* const kFormat = "crawlerlab.session";
const int kVersion = 1;

// A class for lupdate to see the context of the tr() calls below (a free tr() would be "crawlerlab::gui").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(SessionFile)
};

template <typename T>
QJsonArray toArray(const std::vector<T>& values) {
    QJsonArray array;
    for (T v : values) array.append(static_cast<double>(v));
    return array;
}

// What a table element must be to save and reload as the same value: a finite number within float range
// for V, R and Q (converting a larger double to float is undefined), a set of the four actions for visited.
bool fits(double v, core::Value*) {
    return std::isfinite(v) && std::fabs(v) <= std::numeric_limits<core::Value>::max();
}
bool fits(double v, core::ActionMask*) {
    return v >= 0 && v <= 15 && v == std::floor(v);
}
QString expected(core::Value*) {
    return Text::tr("a number (at most 3.4e38 in size)");
}
QString expected(core::ActionMask*) {
    return Text::tr("a whole number from 0 to 15 (a set of actions)");
}

// Reads `key` of `tables` into `out`; a missing key leaves it empty (the agent had no such table).
template <typename T>
bool readArray(const QJsonObject& tables, const char* key, std::vector<T>& out, QString* problem) {
    const QJsonValue value = tables.value(QLatin1String(key));
    if (value.isUndefined()) return true;
    if (!value.isArray()) {
        *problem = Text::tr("tables.%1 must be an array of numbers").arg(QLatin1String(key));
        return false;
    }
    const QJsonArray array = value.toArray();
    out.clear();
    for (int i = 0; i < array.size(); ++i) {
        if (!array[i].isDouble() || !fits(array[i].toDouble(), static_cast<T*>(nullptr))) {
            *problem = Text::tr("tables.%1[%2] must be %3")
                           .arg(QLatin1String(key))
                           .arg(i)
                           .arg(expected(static_cast<T*>(nullptr)));
            return false;
        }
        out.push_back(static_cast<T>(array[i].toDouble()));
    }
    return true;
}

// Reads a whole number from 0 to `max` (the field's range; a larger double does not convert), or `fallback`.
bool readWhole(const QJsonObject& root, const char* key, double max, double fallback, double* out, QString* problem) {
    const QJsonValue v = root.value(QLatin1String(key));
    *out = v.isUndefined() ? fallback : v.toDouble();
    if (v.isUndefined()) return true;
    if (!v.isDouble() || !(*out >= 0 && *out <= max) || *out != std::floor(*out)) {
        *problem = Text::tr("%1 must be a whole number from 0 to %2").arg(QLatin1String(key)).arg(max, 0, 'f', 0);
        return false;
    }
    return true;
}

bool readPlugin(const QJsonObject& root, const char* key, QString* id, ParameterSet* parameters, QString* problem) {
    const QJsonObject part = root.value(QLatin1String(key)).toObject();
    *id = part.value(QStringLiteral("plugin")).toString();
    if (id->isEmpty()) {
        *problem = Text::tr("%1.plugin must name a plugin").arg(QLatin1String(key));
        return false;
    }
    const QJsonValue values = part.value(QStringLiteral("parameters"));
    if (!values.isUndefined() && !values.isObject()) {
        *problem = Text::tr("%1.parameters must be an object").arg(QLatin1String(key));
        return false;
    }
    *parameters = values.toObject().toVariantMap();
    return true;
}
}  // namespace

QByteArray sessionToJson(const SessionFile& session) {
    const SessionChoice& c = session.choice;
    QJsonObject environment{{QStringLiteral("plugin"), c.environmentId},
                            {QStringLiteral("parameters"), QJsonObject::fromVariantMap(c.environmentParameters)}};
    if (c.world) environment[QStringLiteral("world")] = QJsonDocument::fromJson(worldToJson(*c.world)).object();
    const QJsonObject algorithm{{QStringLiteral("plugin"), c.agentId},
                                {QStringLiteral("parameters"), QJsonObject::fromVariantMap(c.agentParameters)}};
    QJsonObject tables;
    const AgentSnapshot& t = session.tables;
    if (!t.values.empty()) tables[QStringLiteral("values")] = toArray(t.values);
    if (!t.rewards.empty()) tables[QStringLiteral("rewards")] = toArray(t.rewards);
    if (!t.q.empty()) tables[QStringLiteral("q")] = toArray(t.q);
    if (!t.visited.empty()) tables[QStringLiteral("visited")] = toArray(t.visited);
    const QJsonObject root{{QStringLiteral("format"), QLatin1String(kFormat)},
                           {QStringLiteral("version"), kVersion},
                           {QStringLiteral("environment"), environment},
                           {QStringLiteral("algorithm"), algorithm},
                           {QStringLiteral("seed"), static_cast<double>(c.seed)},
                           {QStringLiteral("steps"), static_cast<double>(session.steps)},
                           {QStringLiteral("episodes"), static_cast<double>(session.episodes)},
                           {QStringLiteral("tables"), tables}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<SessionFile> parseSession(const QByteArray& json, const QString& source, QString* error) {
    QString problem;
    const auto fail = [&](const QString& what) -> std::optional<SessionFile> {
        if (error) *error = Text::tr("%1: %2").arg(source, what);
        return std::nullopt;
    };
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return fail(Text::tr("not JSON (%1 at offset %2)").arg(parseError.errorString()).arg(parseError.offset));
    const QJsonObject root = document.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormat))
        return fail(Text::tr("format must be \"%1\"").arg(QLatin1String(kFormat)));
    if (root.value(QStringLiteral("version")).toInt() != kVersion)
        return fail(Text::tr("version must be %1").arg(kVersion));
    SessionFile session;
    SessionChoice& c = session.choice;
    if (!readPlugin(root, "environment", &c.environmentId, &c.environmentParameters, &problem)) return fail(problem);
    if (!readPlugin(root, "algorithm", &c.agentId, &c.agentParameters, &problem)) return fail(problem);
    const QJsonValue world = root.value(QStringLiteral("environment")).toObject().value(QStringLiteral("world"));
    if (!world.isUndefined()) {
        QString worldError;
        c.world = parseWorld(QJsonDocument(world.toObject()).toJson(), source + Text::tr(" (environment.world)"),
                             &worldError);
        if (!c.world) {
            if (error) *error = worldError;
            return std::nullopt;
        }
    }
    // Counters up to 2^53, the largest whole numbers a JSON number keeps exactly.
    const double maxCounter = 9007199254740992.0;
    double seed = 1, steps = 0, episodes = 0;
    if (!readWhole(root, "seed", std::numeric_limits<uint32_t>::max(), 1, &seed, &problem) ||
        !readWhole(root, "steps", maxCounter, 0, &steps, &problem) ||
        !readWhole(root, "episodes", maxCounter, 0, &episodes, &problem))
        return fail(problem);
    c.seed = static_cast<uint32_t>(seed);
    session.steps = static_cast<long long>(steps);
    session.episodes = static_cast<long long>(episodes);
    const QJsonObject tables = root.value(QStringLiteral("tables")).toObject();
    AgentSnapshot& t = session.tables;
    if (!readArray(tables, "values", t.values, &problem) || !readArray(tables, "rewards", t.rewards, &problem) ||
        !readArray(tables, "q", t.q, &problem) || !readArray(tables, "visited", t.visited, &problem))
        return fail(problem);
    return session;
}

std::optional<SessionFile> loadSession(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = Text::tr("%1: cannot read (%2)").arg(path, file.errorString());
        return std::nullopt;
    }
    return parseSession(file.readAll(), path, error);
}

bool saveSession(const SessionFile& session, const QString& path, QString* error) {
    QString reason;
    if (!writeFileAtomically(path, sessionToJson(session), &reason)) {
        if (error) *error = Text::tr("%1: cannot write (%2)").arg(path, reason);
        return false;
    }
    return true;
}

}  // namespace crawlerlab::gui

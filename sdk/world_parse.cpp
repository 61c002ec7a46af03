// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// parseWorld(): world format v1 (docs/world-format.md). Students write these
// files by hand, so every error is one line that names the key, the row and
// column of the bad value, and what was expected; unknown keys are errors
// because a misspelt key would otherwise be silently ignored.
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include "sdk/json_duplicate_keys.h"
#include "sdk/world_file.h"
#include "sdk/world_json_read.h"

namespace crawlerlab {

namespace {

using namespace worldjson;

const int kMaxSide = 1024;

bool readMap(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue map = root.value(QLatin1String("map"));
    int starts = 0;
    if (!map.isUndefined()) {
        if (!rd.expectRows(map, QStringLiteral("map"), w.rows, QStringLiteral("strings"))) return false;
        const QJsonArray lines = map.toArray();
        for (int r = 0; r < w.rows; ++r) {
            const QString path = QStringLiteral("map[%1]").arg(r);
            if (!lines[r].isString())
                return rd.fail(
                    path, QCoreApplication::translate("WorldFile", "expected a string, got ") + describe(lines[r]));
            const QList<uint> line = lines[r].toString().toUcs4();
            if (line.size() != w.cols)
                return rd.fail(
                    path,
                    QCoreApplication::translate("WorldFile", "expected %1 cells, got %2").arg(w.cols).arg(line.size()));
            for (int c = 0; c < w.cols; ++c) {
                const core::StateId s = w.stateAt(r, c);
                switch (line[c]) {
                case '.': w.cells[s] = core::CellKind::Free; break;
                case '#': w.cells[s] = core::CellKind::Wall; break;
                case 'T': w.cells[s] = core::CellKind::Terminal; break;
                case 'C': w.cells[s] = core::CellKind::Cliff; break;
                case 'S':
                    if (starts++ > 0)
                        return rd.fail(QStringLiteral("map[%1][%2]").arg(r).arg(c),
                                       QCoreApplication::translate("WorldFile",
                                                                   "a second start cell 'S' (the first is at [%1,%2])")
                                           .arg(w.start / w.cols)
                                           .arg(w.start % w.cols));
                    w.cells[s] = core::CellKind::Start;
                    w.start = s;
                    break;
                default:
                    return rd.fail(
                        QStringLiteral("map[%1][%2]").arg(r).arg(c),
                        QCoreApplication::translate("WorldFile", "unknown cell '%1' (expected one of . # S T C)")
                            .arg(printable(QString::fromUcs4(reinterpret_cast<const char32_t*>(&line[c]), 1))));
                }
            }
        }
    }
    if (starts == 0 && w.cells[0] == core::CellKind::Wall)
        return rd.fail(
            QStringLiteral("map"),
            QCoreApplication::translate("WorldFile", "no start cell 'S', and the default start [0,0] is a wall"));
    return true;
}

bool readEdgesAndSlip(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue edges = root.value(QLatin1String("edges"));
    if (!edges.isUndefined()) {
        if (edges == QJsonValue(QStringLiteral("block")))
            w.edges = core::EdgeRule::Block;
        else if (edges == QJsonValue(QStringLiteral("bounce")))
            w.edges = core::EdgeRule::Bounce;
        else
            return rd.fail(
                QStringLiteral("edges"),
                QCoreApplication::translate("WorldFile", "expected \"block\" or \"bounce\", got ") + describe(edges));
    }
    const QJsonValue slip = root.value(QLatin1String("slip"));
    if (!slip.isUndefined()) {
        if (!rd.number(slip, QStringLiteral("slip"), &w.slip)) return false;
        if (!(w.slip >= 0 && w.slip <= 1))
            return rd.fail(
                QStringLiteral("slip"),
                QCoreApplication::translate("WorldFile", "expected a probability from 0 to 1, got ") + describe(slip));
    }
    return true;
}

bool readRewards(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue rewards = root.value(QLatin1String("rewards"));
    if (rewards.isUndefined()) return true;
    if (!rewards.isObject())
        return rd.fail(QStringLiteral("rewards"),
                       QCoreApplication::translate("WorldFile", "expected an object with up, down, left, right, got ") +
                           describe(rewards));
    const QJsonObject table = rewards.toObject();
    const QStringList actions = {QStringLiteral("up"), QStringLiteral("down"), QStringLiteral("left"),
                                 QStringLiteral("right")};
    if (!rd.knownKeys(table, QStringLiteral("rewards."), actions)) return false;
    for (int a = 0; a < core::kActionCount; ++a) {
        const QJsonValue m = table.value(actions[a]);
        if (m.isUndefined()) continue;  // a missing action pays 0 everywhere
        if (!rd.matrix(m, QStringLiteral("rewards.") + actions[a], w.rows, w.cols, w.rewards.data() + a,
                       core::kActionCount))
            return false;
    }
    return true;
}

bool readCell(Reader& rd, const QJsonValue& v, const QString& path, const World& w, core::StateId* out) {
    const QJsonArray pair = v.toArray();
    if (!v.isArray() || pair.size() != 2 || !isInteger(pair[0]) || !isInteger(pair[1]))
        return rd.fail(path,
                       QCoreApplication::translate("WorldFile", "expected a cell [row, col], got ") + describe(v));
    const double r = pair[0].toDouble(), c = pair[1].toDouble();
    if (r < 0 || r >= w.rows || c < 0 || c >= w.cols)
        return rd.fail(path, QCoreApplication::translate("WorldFile", "cell %1 is off the %2x%3 grid")
                                 .arg(describe(v))
                                 .arg(w.rows)
                                 .arg(w.cols));
    *out = w.stateAt(static_cast<int>(r), static_cast<int>(c));
    if (w.cells[*out] == core::CellKind::Wall)
        return rd.fail(path, QCoreApplication::translate("WorldFile", "cell %1 is a wall").arg(describe(v)));
    return true;
}

bool readJumps(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue jumps = root.value(QLatin1String("jumps"));
    if (jumps.isUndefined()) return true;
    if (!jumps.isArray())
        return rd.fail(QStringLiteral("jumps"),
                       QCoreApplication::translate("WorldFile", "expected an array, got ") + describe(jumps));
    const QJsonArray list = jumps.toArray();
    const QStringList keys = {QStringLiteral("from"), QStringLiteral("to"), QStringLiteral("reward")};
    for (int i = 0; i < list.size(); ++i) {
        const QString path = QStringLiteral("jumps[%1]").arg(i);
        if (!list[i].isObject())
            return rd.fail(path,
                           QCoreApplication::translate("WorldFile", "expected an object {from, to, reward}, got ") +
                               describe(list[i]));
        const QJsonObject j = list[i].toObject();
        if (!rd.knownKeys(j, path + QLatin1Char('.'), keys)) return false;
        core::Jump jump = {0, 0, 0};
        for (const QString& key : {QStringLiteral("from"), QStringLiteral("to")})
            if (!j.contains(key))
                return rd.fail(path + QLatin1Char('.') + key,
                               QCoreApplication::translate("WorldFile", "missing (expected a cell [row, col])"));
        if (!readCell(rd, j.value(QLatin1String("from")), path + QStringLiteral(".from"), w, &jump.from)) return false;
        // An episode ends in a terminal: nothing leaves it (docs/world-format.md, "The transition rule").
        if (w.cells[jump.from] == core::CellKind::Terminal)
            return rd.fail(path + QStringLiteral(".from"),
                           QCoreApplication::translate("WorldFile",
                                                       "cell %1 is a terminal: an episode ends there, so no jump "
                                                       "can leave it")
                               .arg(describe(j.value(QLatin1String("from")))));
        if (!readCell(rd, j.value(QLatin1String("to")), path + QStringLiteral(".to"), w, &jump.to)) return false;
        if (j.contains(QLatin1String("reward")) &&
            !rd.number(j.value(QLatin1String("reward")), path + QStringLiteral(".reward"), &jump.reward))
            return false;
        for (size_t k = 0; k < w.jumps.size(); ++k)
            if (w.jumps[k].from == jump.from)
                return rd.fail(path + QStringLiteral(".from"),
                               QCoreApplication::translate("WorldFile", "jumps[%1] already leaves this cell").arg(k));
        w.jumps.push_back(jump);
    }
    return true;
}

bool readWind(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue wind = root.value(QLatin1String("wind"));
    if (wind.isUndefined()) return true;
    if (!wind.isArray())
        return rd.fail(QStringLiteral("wind"),
                       QCoreApplication::translate("WorldFile", "expected an array of %1 integers, got ").arg(w.cols) +
                           describe(wind));
    const QJsonArray list = wind.toArray();
    if (list.size() != w.cols)
        return rd.fail(
            QStringLiteral("wind"),
            QCoreApplication::translate("WorldFile", "expected %1 columns, got %2").arg(w.cols).arg(list.size()));
    w.wind.resize(static_cast<size_t>(w.cols));
    for (int c = 0; c < w.cols; ++c) {
        int push = 0;
        if (!rd.integer(list[c], QStringLiteral("wind[%1]").arg(c), 0, 127, &push)) return false;
        w.wind[static_cast<size_t>(c)] = static_cast<int8_t>(push);
    }
    return true;
}

bool readText(Reader& rd, const QJsonObject& root, const char* key, QString* out) {
    const QJsonValue v = root.value(QLatin1String(key));
    if (v.isUndefined()) return true;
    if (!v.isString())
        return rd.fail(QLatin1String(key),
                       QCoreApplication::translate("WorldFile", "expected a string, got ") + describe(v));
    *out = v.toString();
    return true;
}

bool readWorld(Reader& rd, const QJsonObject& root, World& w) {
    const QJsonValue format = root.value(QLatin1String("format"));
    if (format != QJsonValue(QStringLiteral("crawlerlab.world")))
        return rd.fail(
            QStringLiteral("format"),
            QCoreApplication::translate("WorldFile", "expected \"crawlerlab.world\", got ") + describe(format));
    const QJsonValue version = root.value(QLatin1String("version"));
    if (!isInteger(version) || version.toDouble() != 1)
        return rd.fail(QStringLiteral("version"),
                       QCoreApplication::translate("WorldFile", "expected 1 (the only version there is), got ") +
                           describe(version));
    const QStringList keys = {"format", "version", "name",    "description", "rows",  "cols", "map",
                              "edges",  "slip",    "rewards", "arrive",      "jumps", "wind"};
    if (!rd.knownKeys(root, QString(), keys)) return false;
    int rows = 0, cols = 0;
    if (!rd.integer(root.value(QLatin1String("rows")), QStringLiteral("rows"), 1, kMaxSide, &rows)) return false;
    if (!rd.integer(root.value(QLatin1String("cols")), QStringLiteral("cols"), 1, kMaxSide, &cols)) return false;
    w = World::blank(rows, cols);
    if (!readText(rd, root, "name", &w.name) || !readText(rd, root, "description", &w.description)) return false;
    if (!readMap(rd, root, w) || !readEdgesAndSlip(rd, root, w) || !readRewards(rd, root, w)) return false;
    const QJsonValue arrive = root.value(QLatin1String("arrive"));
    if (!arrive.isUndefined()) {
        w.arrive.assign(static_cast<size_t>(w.stateCount()), 0);
        if (!rd.matrix(arrive, QStringLiteral("arrive"), rows, cols, w.arrive.data(), 1)) return false;
    }
    return readJumps(rd, root, w) && readWind(rd, root, w);
}

}  // namespace

std::optional<World> parseWorld(const QByteArray& json, const QString& source, QString* error) {
    Reader rd(source);
    World w;
    bool ok = false;
    if (json.trimmed().isEmpty()) {
        rd.fail(QString(), QCoreApplication::translate("WorldFile", "the file is empty (expected a JSON object)"));
    } else {
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
        if (parseError.error != QJsonParseError::NoError) {
            rd.fail(lineAndColumn(json, parseError.offset),
                    QCoreApplication::translate("WorldFile", "invalid JSON: ") + parseError.errorString());
        } else if (!doc.isObject()) {
            rd.fail(QString(),
                    QCoreApplication::translate(
                        "WorldFile", "expected a JSON object {\"format\": \"crawlerlab.world\", ...}, got ") +
                        (doc.isArray() ? QCoreApplication::translate("WorldFile", "an array")
                                       : QCoreApplication::translate("WorldFile", "a single value")));
        } else if (const QString repeated = firstDuplicateKey(json); !repeated.isEmpty()) {
            // QJsonDocument kept the last of the two without a word; a repeated key is as suspect as an unknown one.
            rd.fail(printable(repeated),
                    QCoreApplication::translate("WorldFile", "the key appears twice (a key may be given only once)"));
        } else {
            ok = readWorld(rd, doc.object(), w);
        }
    }
    if (!ok) {
        if (error) *error = rd.error;
        return std::nullopt;
    }
    if (error) error->clear();
    return w;
}

}  // namespace crawlerlab

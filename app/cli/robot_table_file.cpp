// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robot_table_file.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <cmath>
#include <cstring>
#include <optional>

#include "arguments.h"
#include "core/protocol/wire.h"
#include "robotlink/table_json.h"
#include "sdk/input_file.h"
#include "sdk/json_duplicate_keys.h"
#include "sdk/world_json_read.h"

namespace crawlerlab::cli {

namespace proto = core::protocol;

namespace {

// A table file is a few kilobytes; anything this large is not one.
const qint64 kMaxTableFileSize = 4 * 1024 * 1024;

// A table of the file whose element count does not fit a grid of `rows` x `cols` (the file's own or the robot's).
struct CountMismatch {
    const char* key;
    size_t elements, wanted;
};

std::optional<CountMismatch> countMismatch(const TableFile& t, int rows, int cols) {
    const size_t states = static_cast<size_t>(rows) * cols;
    if (t.rewards && t.rewards->size() != states * 4 * 2)
        return CountMismatch{"rewards", t.rewards->size() / 2, states * 4};
    if (t.values && t.values->size() != states * 4) return CountMismatch{"values", t.values->size() / 4, states};
    return std::nullopt;
}
}  // namespace

TableFile readTableFile(const QString& file) {
    // `put -` reads the tables from standard input (`robot get --out - | ... | robot put -`).
    const QString path = file == QLatin1String("-") ? QStringLiteral("stdin") : file;
    const auto fail = [&](const QString& what) {
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "put %1: %2").arg(path, what));
    };
    TableFile t;
    t.path = path;
    QString reason;
    const std::optional<QByteArray> text = readInput(file, kMaxTableFileSize, &reason);
    if (!text) fail(reason);
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(*text, &parseError);
    if (doc.isNull())
        fail(
            QStringLiteral("%1: %2").arg(worldjson::lineAndColumn(*text, parseError.offset), parseError.errorString()));
    if (!doc.isObject())
        fail(QCoreApplication::translate("CrawlerLabCli", "expected a JSON object, as get --out writes"));
    if (const QString repeated = firstDuplicateKey(*text); !repeated.isEmpty())
        fail(QCoreApplication::translate("CrawlerLabCli", "%1: the key appears twice").arg(repeated));
    const QJsonObject o = doc.object();
    // What `robot get --out` writes, and nothing else: a misspelt key ("value") would be dropped without a word.
    static const QStringList kKeys = {"rows", "cols", "rewards", "values", "rewards_crc", "values_crc"};
    for (const QString& key : o.keys())
        if (!kKeys.contains(key))
            fail(QCoreApplication::translate("CrawlerLabCli", "%1: unknown key (expected %2)")
                     .arg(key, kKeys.join(QStringLiteral(", "))));
    for (const char* key : {"rows", "cols"}) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined()) continue;
        const double d = v.toDouble(-1);
        if (!v.isDouble() || d < 1 || d > 255 || d != std::floor(d))
            fail(QCoreApplication::translate("CrawlerLabCli", "%1: expected a whole number from 1 to 255").arg(key));
        (std::strcmp(key, "rows") == 0 ? t.rows : t.cols) = static_cast<int>(d);
    }
    if (!o.contains("rewards") && !o.contains("values"))
        fail(QCoreApplication::translate("CrawlerLabCli", "the file has no rewards or values"));
    if (o.contains("rewards") &&
        !(t.rewards = robot::tableFromJson(o["rewards"], proto::TableId::Rewards, t.cols, &reason)))
        fail(reason);
    if (o.contains("values") &&
        !(t.values = robot::tableFromJson(o["values"], proto::TableId::Values, t.cols, &reason)))
        fail(reason);
    // A table of the wrong length is that, not a checksum that does not match (the robot's size is checked later).
    if (t.rows > 0 && t.cols > 0)
        if (const std::optional<CountMismatch> m = countMismatch(t, t.rows, t.cols))
            fail(QCoreApplication::translate("CrawlerLabCli", "%1: %2 elements, the file's %3x%4 grid has %5")
                     .arg(QLatin1String(m->key))
                     .arg(m->elements)
                     .arg(t.rows)
                     .arg(t.cols)
                     .arg(m->wanted));
    // The checksums get writes: a table edited since, or a checksum typed by hand, is not put unnoticed.
    const auto checkCrc = [&](const char* key, const std::optional<std::vector<uint8_t>>& table, const char* of) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined()) return;
        const double d = v.toDouble(-1);
        if (!v.isDouble() || d < 0 || d > 65535 || d != std::floor(d))
            fail(QCoreApplication::translate("CrawlerLabCli", "%1: expected a whole number from 0 to 65535").arg(key));
        if (!table)
            fail(QCoreApplication::translate("CrawlerLabCli", "%1: the file has no %2").arg(key, QLatin1String(of)));
        const uint16_t crc = proto::crc16(table->data(), table->size());
        if (crc != static_cast<uint16_t>(d))
            fail(QCoreApplication::translate("CrawlerLabCli",
                                             "%1: %2 is not the checksum of the %3 (%4): they changed after get; "
                                             "remove the key to put them as they are")
                     .arg(QLatin1String(key))
                     .arg(static_cast<int>(d))
                     .arg(QLatin1String(of))
                     .arg(crc));
    };
    checkCrc("rewards_crc", t.rewards, "rewards");
    checkCrc("values_crc", t.values, "values");
    return t;
}

// The file's tables must be the robot's size.
void checkAgainstRobot(const TableFile& t, const proto::HelloInfo& h) {
    if ((t.rows != 0 && t.rows != h.rows) || (t.cols != 0 && t.cols != h.cols))
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "put %1: the file is for a %2x%3 grid, the robot has %4x%5")
                .arg(t.path)
                .arg(t.rows)
                .arg(t.cols)
                .arg(h.rows)
                .arg(h.cols));
    if (const std::optional<CountMismatch> m = countMismatch(t, h.rows, h.cols))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "put %1: %2: the file has %3 elements, the robot's %4x%5 grid %6")
                             .arg(t.path, QLatin1String(m->key))
                             .arg(m->elements)
                             .arg(h.rows)
                             .arg(h.cols)
                             .arg(m->wanted));
}

}  // namespace crawlerlab::cli

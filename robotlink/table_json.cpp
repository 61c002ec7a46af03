// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "robotlink/table_json.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QLocale>
#include <cmath>
#include <limits>

#include "core/protocol/wire.h"
#include "core/types.h"

namespace crawlerlab::robot {

namespace {
const double kQ16 = 65536.0;

void setError(QString* error, const QString& text) {
    if (error) *error = text;
}

QString describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double: return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QJsonValue::String: return QStringLiteral("\"%1\"").arg(v.toString().left(40));
    case QJsonValue::Array: return QCoreApplication::translate("RobotTables", "a list");
    case QJsonValue::Object: return QCoreApplication::translate("RobotTables", "an object");
    default: return QCoreApplication::translate("RobotTables", "nothing");
    }
}
}  // namespace

std::optional<uint16_t> parameterToQ15(double value, QString* error) {
    // NaN compares false with everything: a plain range check would let it through as 0.
    if (!std::isfinite(value) || value < 0 || value > 1) {
        setError(error, QCoreApplication::translate("RobotTables", "expected a number in [0, 1], got %1")
                            .arg(QString::number(value, 'g', QLocale::FloatingPointShortest)));
        return std::nullopt;
    }
    return static_cast<uint16_t>(std::lround(value * 32768.0));
}

std::optional<int32_t> valueToQ16(double value) {
    // Compared as a double before the conversion: 32767.9999999 rounds to 2^31, which an int32 cannot hold.
    const double steps = std::nearbyint(value * kQ16);
    if (!std::isfinite(steps) || steps < std::numeric_limits<int32_t>::min() ||
        steps > std::numeric_limits<int32_t>::max())
        return std::nullopt;
    return static_cast<int32_t>(steps);
}

QJsonObject tablesToJson(int rows, int cols, const std::vector<uint8_t>& r, const std::vector<uint8_t>& v) {
    QJsonArray rewards, values;
    for (size_t i = 0; i + 1 < r.size(); i += 2) rewards.append(proto::readI16(&r[i]));
    for (size_t i = 0; i + 3 < v.size(); i += 4) values.append(proto::readI32(&v[i]) / kQ16);
    return {{"rows", rows},
            {"cols", cols},
            {"rewards", rewards},
            {"values", values},
            {"rewards_crc", proto::crc16(r.data(), r.size())},
            {"values_crc", proto::crc16(v.data(), v.size())}};
}

std::optional<std::vector<uint8_t>> tableFromJson(const QJsonValue& list, proto::TableId table, int cols,
                                                  QString* error) {
    const bool rewards = table == proto::TableId::Rewards;
    const char* key = rewards ? "rewards" : "values";
    if (!list.isArray()) {
        setError(error, QCoreApplication::translate("RobotTables", "%1: expected a list of numbers, got %2")
                            .arg(QLatin1String(key), describe(list)));
        return std::nullopt;
    }
    const QJsonArray elements = list.toArray();
    const size_t count = static_cast<size_t>(elements.size());
    std::vector<uint8_t> bytes(count * proto::tableElementSize(static_cast<uint8_t>(table)));
    for (size_t i = 0; i < count; ++i) {
        const QJsonValue e = elements[static_cast<int>(i)];
        const size_t state = rewards ? i / 4 : i;
        // The element, and its cell when the grid's width is known.
        QString where = QStringLiteral("%1[%2]").arg(QLatin1String(key)).arg(i);
        if (cols > 0 && rewards)
            where += QCoreApplication::translate("RobotTables", " (row %1, column %2, %3)")
                         .arg(state / cols)
                         .arg(state % cols)
                         .arg(QLatin1String(core::actionName(static_cast<int>(i % 4))));
        else if (cols > 0)
            where +=
                QCoreApplication::translate("RobotTables", " (row %1, column %2)").arg(state / cols).arg(state % cols);
        const auto refuse = [&](const QString& what) {
            setError(error, where + QStringLiteral(": ") + what);
            return std::nullopt;
        };
        if (!e.isDouble() || !std::isfinite(e.toDouble()))
            return refuse(QCoreApplication::translate("RobotTables", "expected a number, got %1").arg(describe(e)));
        const double x = e.toDouble();
        if (rewards) {
            if (x != std::floor(x) || x < std::numeric_limits<int16_t>::min() ||
                x > std::numeric_limits<int16_t>::max())
                return refuse(QCoreApplication::translate(
                                  "RobotTables", "%1 is not a whole number of encoder counts from -32768 to 32767")
                                  .arg(describe(e)));
            proto::writeU16(&bytes[i * 2], static_cast<uint16_t>(static_cast<int16_t>(x)));
        } else {
            const std::optional<int32_t> q16 = valueToQ16(x);
            if (!q16)
                return refuse(
                    QCoreApplication::translate("RobotTables", "%1 is outside what the robot holds, -32768 to %2")
                        .arg(describe(e))
                        .arg(QString::number(std::numeric_limits<int32_t>::max() / kQ16, 'g',
                                             QLocale::FloatingPointShortest)));
            proto::writeU32(&bytes[i * 4], static_cast<uint32_t>(*q16));
        }
    }
    return bytes;
}

}  // namespace crawlerlab::robot

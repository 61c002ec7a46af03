// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/world_json_read.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <cmath>
#include <limits>

namespace crawlerlab {
namespace worldjson {

QString printable(const QString& text) {
    QString out = text;
    for (QChar& ch : out)
        if (ch.category() == QChar::Other_Control || ch == QChar::LineSeparator || ch == QChar::ParagraphSeparator)
            ch = QLatin1Char('?');
    return out;
}

QString describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Undefined: return QCoreApplication::translate("WorldFile", "nothing (the key is missing)");
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double: return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QJsonValue::String: {
        QString s = v.toString();
        if (s.size() > 40) s = s.left(37) + QStringLiteral("...");
        return QLatin1Char('"') + printable(s) + QLatin1Char('"');
    }
    case QJsonValue::Array: {
        // Short arrays of numbers (cells like [7,1]) are quoted; anything else is named.
        const QJsonArray a = v.toArray();
        if (a.size() <= 4) {
            QStringList parts;
            for (const QJsonValue& e : a) {
                if (!e.isDouble()) return QCoreApplication::translate("WorldFile", "an array");
                parts << describe(e);
            }
            return QLatin1Char('[') + parts.join(QLatin1Char(',')) + QLatin1Char(']');
        }
        return QCoreApplication::translate("WorldFile", "an array of %1").arg(a.size());
    }
    case QJsonValue::Object: return QCoreApplication::translate("WorldFile", "an object");
    }
    return QCoreApplication::translate("WorldFile", "something else");
}

bool isInteger(const QJsonValue& v) {
    if (!v.isDouble()) return false;
    const double d = v.toDouble();
    return std::isfinite(d) && std::floor(d) == d;
}

QString lineAndColumn(const QByteArray& json, int offset) {
    if (offset < 0) offset = 0;
    if (offset > json.size()) offset = static_cast<int>(json.size());
    int line = 1, column = 1;
    for (int i = 0; i < offset; ++i) {
        const unsigned char ch = static_cast<unsigned char>(json[i]);
        if (ch == '\n') {
            ++line;
            column = 1;
        } else if ((ch & 0xC0) != 0x80) {  // UTF-8 continuation bytes are part of the previous character
            ++column;
        }
    }
    return QCoreApplication::translate("WorldFile", "line %1, column %2").arg(line).arg(column);
}

bool Reader::fail(const QString& path, const QString& message) {
    if (error.isEmpty()) {
        error = source_ + QStringLiteral(": ");
        if (!path.isEmpty()) error += path + QStringLiteral(": ");
        error += message;
    }
    return false;
}

bool Reader::number(const QJsonValue& v, const QString& path, core::Value* out) {
    if (!v.isDouble())
        return fail(path, QCoreApplication::translate("WorldFile", "expected a number, got ") + describe(v));
    const double d = v.toDouble();
    if (!std::isfinite(d) || std::fabs(d) > std::numeric_limits<core::Value>::max())
        return fail(
            path, QCoreApplication::translate("WorldFile", "expected a finite number (at most 3.4e38 in size), got ") +
                      describe(v));
    *out = static_cast<core::Value>(d);
    return true;
}

bool Reader::integer(const QJsonValue& v, const QString& path, int low, int high, int* out) {
    if (!isInteger(v) || v.toDouble() < low || v.toDouble() > high)
        return fail(path, QCoreApplication::translate("WorldFile", "expected an integer from %1 to %2, got %3")
                              .arg(low)
                              .arg(high)
                              .arg(describe(v)));
    *out = static_cast<int>(v.toDouble());
    return true;
}

bool Reader::expectRows(const QJsonValue& v, const QString& path, int rows, const QString& what) {
    if (!v.isArray())
        return fail(path, QCoreApplication::translate("WorldFile", "expected an array of %1 rows (%2), got %3")
                              .arg(rows)
                              .arg(what, describe(v)));
    const auto size = v.toArray().size();
    if (size != rows)
        return fail(path, QCoreApplication::translate("WorldFile", "expected %1 rows, got %2").arg(rows).arg(size));
    return true;
}

bool Reader::matrix(const QJsonValue& v, const QString& path, int rows, int cols, core::Value* out, int stride) {
    if (!expectRows(v, path, rows, QCoreApplication::translate("WorldFile", "arrays of numbers"))) return false;
    const QJsonArray m = v.toArray();
    for (int r = 0; r < rows; ++r) {
        const QString rowPath = path + QStringLiteral("[%1]").arg(r);
        const QJsonValue row = m[r];
        if (!row.isArray())
            return fail(rowPath, QCoreApplication::translate("WorldFile", "expected an array of %1 numbers, got %2")
                                     .arg(cols)
                                     .arg(describe(row)));
        const QJsonArray values = row.toArray();
        if (values.size() != cols)
            return fail(
                rowPath,
                QCoreApplication::translate("WorldFile", "expected %1 columns, got %2").arg(cols).arg(values.size()));
        for (int c = 0; c < cols; ++c)
            if (!number(values[c], rowPath + QStringLiteral("[%1]").arg(c), out + (r * cols + c) * stride))
                return false;
    }
    return true;
}

bool Reader::knownKeys(const QJsonObject& object, const QString& prefix, const QStringList& known) {
    for (auto it = object.begin(); it != object.end(); ++it)
        if (!known.contains(it.key()))
            return fail(prefix + printable(it.key()),
                        QCoreApplication::translate("WorldFile", "unknown key (expected one of %1)")
                            .arg(known.join(QStringLiteral(", "))));
    return true;
}

}  // namespace worldjson
}  // namespace crawlerlab

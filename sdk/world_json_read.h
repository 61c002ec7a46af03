// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Private to the SDK: the checked readers parseWorld() is built from. Each
// reader either stores a valid value or records the first error, one line
// "SOURCE: KEY.PATH[row][col]: what was expected, got what".
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include "core/types.h"

namespace crawlerlab {
namespace worldjson {

/** A value as an error message quotes it: "x" (shortened), 3.5, true, null, an array, an object. */
QString describe(const QJsonValue& v);

/** `text` with control characters replaced, so an error stays on one line. */
QString printable(const QString& text);

/** True for a JSON number without a fractional part. */
bool isInteger(const QJsonValue& v);

/** "line L, column C" of a byte offset into `json` (columns count characters, from 1). */
QString lineAndColumn(const QByteArray& json, int offset);

class Reader {
public:
    explicit Reader(const QString& source) : source_(source) {}

    QString error;

    /** Records the error (the first one wins) and returns false. */
    bool fail(const QString& path, const QString& message);

    /** A finite number that also fits a float. */
    bool number(const QJsonValue& v, const QString& path, core::Value* out);

    /** An integer in [low, high]. */
    bool integer(const QJsonValue& v, const QString& path, int low, int high, int* out);

    /** An array of `rows` elements (the elements are checked by the caller). */
    bool expectRows(const QJsonValue& v, const QString& path, int rows, const QString& what);

    /** A rows x cols matrix of numbers, stored at out[(r * cols + c) * stride]. */
    bool matrix(const QJsonValue& v, const QString& path, int rows, int cols, core::Value* out, int stride);

    /** Fails on the first key of `object` not in `known` ("PREFIXkey: unknown key"). */
    bool knownKeys(const QJsonObject& object, const QString& prefix, const QStringList& known);

private:
    QString source_;
};

}  // namespace worldjson
}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The robot's numbers as a person writes them: parameters in [0, 1] (sent as Q1.15) and the tables of
// `crawlerlab-cli robot get --out` and `put` (docs/robot.md): rewards as integers (int16 encoder counts), values
// as doubles (Q16.16, which a double holds exactly). Whatever the robot can hold goes there and back bit for
// bit; anything it cannot hold is refused, naming the element, instead of being clamped or wrapped.
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/protocol/table_transfer.h"

namespace crawlerlab::robot {

namespace proto = core::protocol;

/** `value` as the robot's Q1.15 parameter; nothing for NaN, an infinity or anything outside [0, 1], with why. */
std::optional<uint16_t> parameterToQ15(double value, QString* error);

/** `value` as the robot's Q16.16 V (the nearest step of 1/65536); nothing when it is not finite or does not fit. */
std::optional<int32_t> valueToQ16(double value);

/** R and V as `get --out` writes them: rows, cols, rewards (states × 4), values (states) and the tables' CRCs. */
QJsonObject tablesToJson(int rows, int cols, const std::vector<uint8_t>& rewards, const std::vector<uint8_t>& values);

/**
 * One table of such a file (`list`, the file's "rewards" or "values") as the robot's wire image, for a robot
 * with `cols` columns. Nothing, with `error` naming the element and the cell ("values[24] (row 4, column 4):
 * 32768 is outside what the robot holds, -32768 to 32767.99998"), when an element is not a number, is not an
 * integer reward, or does not fit; a value between two Q16.16 steps goes to the nearer one.
 */
std::optional<std::vector<uint8_t>> tableFromJson(const QJsonValue& list, proto::TableId table, int cols,
                                                  QString* error);

}  // namespace crawlerlab::robot

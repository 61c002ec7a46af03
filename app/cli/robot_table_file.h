// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A table file for `robot put` (docs/robot.md): read and checked before the port is opened, so a bad file never
// reaches the robot; its size is checked against the robot's grid after the Hello.
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/protocol/messages.h"

namespace crawlerlab::cli {

/** The tables of a file as `robot get --out` writes it. */
struct TableFile {
    QString path;
    int rows = 0, cols = 0;  ///< 0 when the file does not say
    std::optional<std::vector<uint8_t>> rewards, values;
};

/** Reads and checks `file` ("-" for standard input, named "stdin"); throws UsageError naming what is wrong. */
TableFile readTableFile(const QString& file);

/** Throws UsageError when the file's tables are not the size of the robot's grid. */
void checkAgainstRobot(const TableFile& t, const core::protocol::HelloInfo& h);

}  // namespace crawlerlab::cli

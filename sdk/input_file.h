// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Reading a file a user names (a world, an experiment, a policy, a robot table) without trusting it: only a
// regular file is opened, so a device that never ends (/dev/zero) or a FIFO that never opens cannot hang or
// exhaust the program, and no more than a limit is ever read, whatever size the file claims. Standard input is
// read the same bounded way, for commands that take "-" for it.
#include <QByteArray>
#include <QIODevice>
#include <QString>
#include <optional>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/**
 * Everything `device` (open for reading) still has, if that is at most `limit` bytes. Returns nothing and sets
 * `reason` ("it is larger than 256 MB", or the read error) otherwise; never reads more than limit + 1 bytes.
 */
CRAWLERLAB_SDK_EXPORT std::optional<QByteArray> readAtMost(QIODevice& device, qint64 limit, QString* reason);

/**
 * The contents of the regular file `path`, at most `limit` bytes. A directory, a device, a FIFO or a socket
 * is refused before it is opened ("it is a device or a pipe, not a regular file"); `reason` says why, without
 * the path (the caller puts its own name for the file in front).
 */
CRAWLERLAB_SDK_EXPORT std::optional<QByteArray> readInputFile(const QString& path, qint64 limit, QString* reason);

/** Standard input to its end, at most `limit` bytes (for the path "-"). */
CRAWLERLAB_SDK_EXPORT std::optional<QByteArray> readStandardInput(qint64 limit, QString* reason);

/** "256 MB", "64 KB", "12 bytes": a limit as the messages say it. */
CRAWLERLAB_SDK_EXPORT QString sizeText(qint64 bytes);

}  // namespace crawlerlab

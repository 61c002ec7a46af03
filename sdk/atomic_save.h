// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Every file CrawlerLab writes (worlds, sessions, exports, charts, CLI output)
// goes through writeFileAtomically(): the new content in a temporary file next
// to the old one, renamed over it only once every byte is on disk. A path that
// names a device or a pipe (/dev/null, a FIFO) is written into instead.
#include <QByteArray>
#include <QString>
#include <QStringList>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/**
 * Writes `data` to `path` atomically. On failure the old file (if any) is left
 * exactly as it was, no temporary file remains, and `reason` gets the system's
 * words for what went wrong ("No space left on device", "File too large",
 * "Permission denied"); `reason` is cleared on success.
 */
CRAWLERLAB_SDK_EXPORT bool writeFileAtomically(const QString& path, const QByteArray& data, QString* reason);

/**
 * The descriptor `path` names when it is one of this process's own (/dev/stdout, /dev/stderr, /dev/fd/N,
 * /proc/self/fd/N, directly or through links); -1 for any other path.
 */
CRAWLERLAB_SDK_EXPORT int ownDescriptor(const QString& path);

/**
 * Opens the named pipe `path` for writing (blocking writes, closed on exec) once a program reads from it,
 * waiting up to two seconds for one; -1 with `reason` ("it is a named pipe that no program reads from").
 */
CRAWLERLAB_SDK_EXPORT int openNamedPipe(const QString& path, QString* reason);

/**
 * Makes the folder `path` and any missing parents. False with `error` "PATH: reason", the system's words for
 * the first folder that could not be made ("Read-only file system", "Permission denied", "Not a directory").
 */
CRAWLERLAB_SDK_EXPORT bool makeFolder(const QString& path, QString* error, QStringList* made = nullptr);
/**
 * Takes back what makeFolder() `made` (its list, parents first) after a write into it failed: each folder that
 * stayed empty is removed, deepest first, so that a full disk leaves no empty folder behind; one that holds a file
 * is kept, and so are its parents.
 */
CRAWLERLAB_SDK_EXPORT void removeEmptyFolders(const QStringList& made);

}  // namespace crawlerlab

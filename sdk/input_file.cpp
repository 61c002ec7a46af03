// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/input_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cstdio>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace crawlerlab {

namespace {
void setReason(QString* reason, const QString& text) {
    if (reason) *reason = text;
}

// Whether `path` names a regular file (following symbolic links), decided before it is opened: opening a FIFO
// for reading waits for a writer, possibly forever.
bool isRegularFile(const QString& path) {
#ifdef Q_OS_UNIX
    struct stat status;
    if (::stat(QFile::encodeName(path).constData(), &status) != 0) return true;  // open() says what is wrong
    return S_ISREG(status.st_mode);
#else
    const QFileInfo info(path);
    return !info.exists() || info.isFile();
#endif
}
}  // namespace

QString sizeText(qint64 bytes) {
    if (bytes >= 1024 * 1024 && bytes % (1024 * 1024) == 0)
        return QCoreApplication::translate("InputFile", "%1 MB").arg(bytes / (1024 * 1024));
    if (bytes >= 1024 && bytes % 1024 == 0) return QCoreApplication::translate("InputFile", "%1 KB").arg(bytes / 1024);
    return QCoreApplication::translate("InputFile", "%1 bytes").arg(bytes);
}

std::optional<QByteArray> readAtMost(QIODevice& device, qint64 limit, QString* reason) {
    QByteArray text;
    const qint64 chunk = 64 * 1024;
    for (;;) {
        // One byte beyond the limit tells a file of exactly `limit` bytes from a longer one.
        const qint64 want = std::min<qint64>(chunk, limit + 1 - text.size());
        const QByteArray part = device.read(want);
        if (part.isEmpty()) {
            // Files and pipes read through QFile block until there is data or the end; a socket-like device may
            // have nothing yet.
            if (device.isSequential() && !qobject_cast<QFileDevice*>(&device) && device.waitForReadyRead(30000))
                continue;
            break;
        }
        text += part;
        if (text.size() > limit) {
            setReason(reason, QCoreApplication::translate("InputFile", "it is larger than %1").arg(sizeText(limit)));
            return std::nullopt;
        }
    }
    if (auto* file = qobject_cast<QFileDevice*>(&device); file && file->error() != QFileDevice::NoError) {
        setReason(reason, file->errorString());
        return std::nullopt;
    }
    return text;
}

std::optional<QByteArray> readInputFile(const QString& path, qint64 limit, QString* reason) {
    if (path.isEmpty()) {  // before QFile, which would also print a warning of its own
        setReason(reason, QCoreApplication::translate("InputFile", "no file is named (the path is empty)"));
        return std::nullopt;
    }
    if (QFileInfo(path).isDir()) {
        setReason(reason, QCoreApplication::translate("InputFile", "it is a directory, not a file"));
        return std::nullopt;
    }
    if (!isRegularFile(path)) {
        setReason(reason, QCoreApplication::translate("InputFile", "it is a device or a pipe, not a regular file"));
        return std::nullopt;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setReason(reason, file.errorString());
        return std::nullopt;
    }
    return readAtMost(file, limit, reason);
}

std::optional<QByteArray> readStandardInput(qint64 limit, QString* reason) {
    QFile in;
    if (!in.open(stdin, QIODevice::ReadOnly)) {
        setReason(reason, in.errorString());
        return std::nullopt;
    }
    return readAtMost(in, limit, reason);
}

}  // namespace crawlerlab

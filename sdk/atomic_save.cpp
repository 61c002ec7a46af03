// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// QSaveFile alone is not enough on a full disk (measured with Qt 6.4.2 under
// RLIMIT_FSIZE, tests/sdk/atomic_save_test.cpp): a buffered write() reports
// success, the error comes only when the buffer is flushed, and commit()
// still renames the truncated file over the old one. A short unbuffered
// write() returns the bytes it managed without an error. So the file is
// opened unbuffered, every write is checked and repeated until all bytes are
// written or the system says why not, and only then committed.
#include "sdk/atomic_save.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStringList>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace crawlerlab {

namespace {
// Writes every byte of `data` to an open file, retrying short writes; false with the system's reason.
bool writeAll(QFileDevice& file, const QByteArray& data, QString* reason) {
    qint64 written = 0;
    while (written < data.size()) {
        const qint64 n = file.write(data.constData() + written, data.size() - written);
        // The retry after a short write is what makes the system name the reason (ENOSPC, EFBIG).
        if (n <= 0) {
            if (reason) *reason = file.errorString();
            return false;
        }
        written += n;
    }
    return true;
}

bool writeIntoDescriptor(int fd, const QByteArray& data, QString* reason);

bool writeIntoNamedPipe(const QString& path, const QByteArray& data, QString* reason) {
    const int fd = openNamedPipe(path, reason);
    if (fd < 0) return false;
    const bool written = writeIntoDescriptor(fd, data, reason);
    ::close(fd);
    return written;
}

// A device or a pipe (/dev/null, /dev/stdout, a FIFO a script reads) is written into, as a shell's `>` would:
// renaming a temporary file over it would replace the device node itself (as root) with a plain file.
bool writeIntoSpecialFile(const QString& path, const QByteArray& data, QString* reason) {
    struct stat status = {};
    if (::stat(QFile::encodeName(path).constData(), &status) == 0 && S_ISFIFO(status.st_mode))
        return writeIntoNamedPipe(path, data, reason);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        if (reason) *reason = file.errorString();
        return false;
    }
    if (!writeAll(file, data, reason)) return false;
    if (reason) reason->clear();
    return true;
}

bool writeIntoDescriptor(int fd, const QByteArray& data, QString* reason) {
    std::fflush(nullptr);  // what this process printed before comes first
    qsizetype done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.constData() + done, static_cast<size_t>(data.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (reason) *reason = QString::fromLocal8Bit(std::strerror(n < 0 ? errno : EIO));
            return false;
        }
        done += n;
    }
    if (reason) reason->clear();
    return true;
}
}  // namespace

// A named pipe is opened only once a program reads from it: a plain open() would wait for a reader forever, so
// a mistyped path (or a reader that died) froze the command without a word. It waits a few seconds for one.
int openNamedPipe(const QString& path, QString* reason) {
    const QByteArray name = QFile::encodeName(path);
    constexpr int kWaitMs = 2000;
    constexpr int kNapMs = 50;
    int fd = -1;
    for (int waited = 0;; waited += kNapMs) {
        fd = ::open(name.constData(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd >= 0 || errno != ENXIO || waited >= kWaitMs) break;
        ::usleep(kNapMs * 1000);
    }
    if (fd < 0) {
        if (reason)
            *reason = errno == ENXIO ? QCoreApplication::translate("AtomicSave",
                                                                   "it is a named pipe that no program reads from "
                                                                   "(waited %1 s)")
                                           .arg(kWaitMs / 1000)
                                     : QString::fromLocal8Bit(std::strerror(errno));
        return -1;
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // from here on as the shell's `>` writes
    return fd;
}

// With stdout redirected to a file,
// /dev/stdout leads to that file: renaming over it would replace the redirect's target, and opening it again
// would truncate what this process already wrote there, so such a path is written to the descriptor itself.
int ownDescriptor(const QString& path) {
    QByteArray at = QFile::encodeName(path);
    for (int hop = 0; hop < 8 && !at.isEmpty(); ++hop) {
        if (at == "/dev/stdout") return STDOUT_FILENO;
        if (at == "/dev/stderr") return STDERR_FILENO;
        for (const char* folder : {"/dev/fd/", "/proc/self/fd/"}) {
            if (!at.startsWith(folder)) continue;
            bool ok = false;
            const int fd = at.mid(static_cast<qsizetype>(std::strlen(folder))).toInt(&ok);
            return ok && fd >= 0 ? fd : -1;
        }
        char target[4096];
        const ssize_t n = ::readlink(at.constData(), target, sizeof target - 1);
        if (n <= 0) return -1;
        at = QByteArray(target, static_cast<qsizetype>(n));
    }
    return -1;
}

bool writeFileAtomically(const QString& path, const QByteArray& data, QString* reason) {
    const int fd = ownDescriptor(path);
    if (fd >= 0) return writeIntoDescriptor(fd, data, reason);
    const QFileInfo existing(path);
    if (existing.exists() && !existing.isFile() && !existing.isDir()) return writeIntoSpecialFile(path, data, reason);
    QSaveFile file(path);
    const auto fail = [&](const QString& why) {
        if (reason) *reason = why;
        file.cancelWriting();
        return false;
    };
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) return fail(file.errorString());
    QString why;
    if (!writeAll(file, data, &why)) return fail(why);
    if (!file.commit()) {
        if (reason) *reason = file.errorString();
        return false;
    }
    if (reason) reason->clear();
    return true;
}

bool makeFolder(const QString& path, QString* error, QStringList* made) {
    const QFileInfo target(path);
    if (target.isDir()) return true;
    // QDir::mkpath does not say why it failed, so each missing folder is made here, from the top down, and the
    // first that cannot be made names the reason.
    QStringList missing;
    for (QFileInfo at(QDir::cleanPath(target.absoluteFilePath())); !at.exists() && !at.isRoot();
         at = QFileInfo(at.absolutePath()))
        missing.prepend(at.absoluteFilePath());
    if (missing.isEmpty()) missing << target.absoluteFilePath();  // exists, but is not a folder
    for (const QString& folder : missing) {
        if (::mkdir(QFile::encodeName(folder).constData(), 0777) == 0) {
            if (made) made->append(folder);
            continue;
        }
        if (errno == EEXIST && QFileInfo(folder).isDir()) continue;
        const int why = errno == EEXIST ? ENOTDIR : errno;  // a file stands where the folder should be
        if (error) *error = path + QStringLiteral(": ") + QString::fromLocal8Bit(std::strerror(why));
        return false;
    }
    return true;
}

void removeEmptyFolders(const QStringList& made) {
    for (auto folder = made.crbegin(); folder != made.crend(); ++folder)
        if (::rmdir(QFile::encodeName(*folder).constData()) != 0) return;  // not empty: it and its parents stay
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "output_target.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "sdk/atomic_save.h"

namespace crawlerlab::grading {

namespace {

QString systemWords(int error) {
    return QString::fromLocal8Bit(std::strerror(error));
}

bool writeAll(int fd, const QByteArray& data, QString* error) {
    qsizetype done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.constData() + done, static_cast<size_t>(data.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            *error = systemWords(n < 0 ? errno : EIO);
            return false;
        }
        done += n;
    }
    return true;
}

}  // namespace

std::unique_ptr<OutputTarget> OutputTarget::open(const QString& path, QString* error) {
    if (path == QLatin1String("-"))
        return std::unique_ptr<OutputTarget>(new OutputTarget(Kind::StandardOutput, -1, {}));
    // The grader's own stdout or stderr, also when redirected to a file: written through that descriptor, after
    // what the grader printed there (opening the file again would write over it).
    const int own = ownDescriptor(path);
    if (own >= 0) {
        const int fd = ::fcntl(own, F_DUPFD_CLOEXEC, 3);
        if (fd < 0) {
            *error = systemWords(errno);
            return nullptr;
        }
        return std::unique_ptr<OutputTarget>(new OutputTarget(Kind::Descriptor, fd, {}));
    }
    const QByteArray name = QFile::encodeName(path);
    struct stat st {};
    const bool exists = ::stat(name.constData(), &st) == 0;
    if (exists && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        // A pipe or device the user named: opened now, as a shell's `>` would, and written into at the end (a
        // named pipe that nobody reads is refused now rather than waited for).
        const int fd = S_ISFIFO(st.st_mode) ? openNamedPipe(path, error)
                                            : ::open(name.constData(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (fd < 0) {
            if (!S_ISFIFO(st.st_mode)) *error = systemWords(errno);
            return nullptr;
        }
        return std::unique_ptr<OutputTarget>(new OutputTarget(Kind::Descriptor, fd, {}));
    }
    // A regular file, through the links the user gave: its folder is fixed now, its name replaced at the end.
    const QFileInfo file(exists ? QFileInfo(path).canonicalFilePath() : QFileInfo(path).absoluteFilePath());
    const QString folder = exists ? file.absolutePath() : QFileInfo(file.absolutePath()).canonicalFilePath();
    const int fd =
        folder.isEmpty() ? -1 : ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        *error = systemWords(folder.isEmpty() ? ENOENT : errno);
        return nullptr;
    }
    std::unique_ptr<OutputTarget> target(new OutputTarget(Kind::RegularFile, fd, QFile::encodeName(file.fileName())));
    target->mode_ = exists ? static_cast<int>(st.st_mode & 07777) : -1;
    return target;
}

OutputTarget::~OutputTarget() {
    if (fd_ >= 0) ::close(fd_);
}

bool OutputTarget::write(const QByteArray& data, QString* error) {
    if (kind_ == Kind::Descriptor) {
        std::fflush(nullptr);  // what the grader printed before comes first
        return writeAll(fd_, data, error);
    }
    if (kind_ == Kind::RegularFile) return replaceFile(data, error);
    return true;
}

bool OutputTarget::replaceFile(const QByteArray& data, QString* error) {
    QByteArray temporary;
    int fd = -1;
    for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
        temporary = "." + name_ + "." + QByteArray::number(QRandomGenerator::system()->generate64(), 36);
        fd = ::openat(fd_, temporary.constData(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        *error = systemWords(errno);
        return false;
    }
    // The file it replaces keeps its permissions, as QSaveFile does.
    bool ok = (mode_ < 0 || ::fchmod(fd, static_cast<mode_t>(mode_)) == 0 || (*error = systemWords(errno), false)) &&
              writeAll(fd, data, error) && (::fsync(fd) == 0 || (*error = systemWords(errno), false));
    if (::close(fd) != 0 && ok) {
        *error = systemWords(errno);
        ok = false;
    }
    // rename() replaces the name itself: a FIFO or a link that took its place meanwhile is neither opened nor
    // followed.
    if (ok && ::renameat(fd_, temporary.constData(), fd_, name_.constData()) != 0) {
        *error = systemWords(errno);
        ok = false;
    }
    if (!ok) ::unlinkat(fd_, temporary.constData(), 0);
    return ok;
}

}  // namespace crawlerlab::grading

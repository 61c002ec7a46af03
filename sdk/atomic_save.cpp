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

#include <QSaveFile>

namespace crawlerlab {

bool writeFileAtomically(const QString& path, const QByteArray& data, QString* reason) {
    QSaveFile file(path);
    const auto fail = [&](const QString& why) {
        if (reason) *reason = why;
        file.cancelWriting();
        return false;
    };
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) return fail(file.errorString());
    qint64 written = 0;
    while (written < data.size()) {
        const qint64 n = file.write(data.constData() + written, data.size() - written);
        // The retry after a short write is what makes the system name the reason (ENOSPC, EFBIG).
        if (n <= 0) return fail(file.errorString());
        written += n;
    }
    if (!file.commit()) {
        if (reason) *reason = file.errorString();
        return false;
    }
    if (reason) reason->clear();
    return true;
}

}  // namespace crawlerlab

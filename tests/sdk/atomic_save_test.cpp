// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// writeFileAtomically(), which every save goes through: a full disk or a
// read-only folder leaves the old file as it was and says why. Plain QSaveFile
// with write() and commit() fails the small-file case on Qt 6.4.2: commit()
// returns true and leaves the first 100 bytes in place of the old file.
#include "sdk/atomic_save.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <cstdio>
#include <future>

#include "tests/support/file_faults.h"

namespace crawlerlab {
namespace {

QByteArray contentOf(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("(unreadable)");
}

// Bytes that are not all alike, so that a misplaced chunk would show.
QByteArray pattern(int size) {
    QByteArray bytes(size, '\0');
    for (int i = 0; i < size; ++i) bytes[i] = static_cast<char>('a' + (i * 7919LL) % 26);
    return bytes;
}

TEST(AtomicSave, WritesEveryByteAndReplacesTheOldFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("out.bin"));
    QString reason = QStringLiteral("stale");
    ASSERT_TRUE(writeFileAtomically(path, "old\n", &reason));
    EXPECT_TRUE(reason.isEmpty());
    const QByteArray big = pattern(1 << 20);
    ASSERT_TRUE(writeFileAtomically(path, big, &reason)) << reason.toStdString();
    EXPECT_EQ(contentOf(path), big);
    EXPECT_EQ(testing::filesIn(dir.path()), QStringList{QStringLiteral("out.bin")});
}

// `size` bytes onto a disk that takes `room`; the child exits 0 if the save failed with "File too large".
void expectFullDiskKeepsTheOldFile(int size, rlim_t room) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("out.bin"));
    ASSERT_TRUE(writeFileAtomically(path, "old\n", nullptr));
    EXPECT_EXIT(
        {
            if (!testing::simulateFullDiskAfter(room)) _exit(3);
            QString reason;
            const bool saved = writeFileAtomically(path, pattern(size), &reason);
            testing::endFullDisk();
            fprintf(stderr, "reason: %s\n", qPrintable(reason));
            _exit(saved ? 1 : 0);
        },
        ::testing::ExitedWithCode(0), "reason: File too large");
    EXPECT_EQ(contentOf(path), QByteArray("old\n"));
    EXPECT_EQ(testing::filesIn(dir.path()), QStringList{QStringLiteral("out.bin")}) << "no temporary file left";
}

TEST(AtomicSave, ASmallFileOnAFullDiskKeepsTheOldOneAndSaysWhy) {
    expectFullDiskKeepsTheOldFile(1000, 100);  // below QFileDevice's 16 KB buffer: the error comes at the flush
}

TEST(AtomicSave, ALargeFileOnAFullDiskKeepsTheOldOneAndSaysWhy) {
    expectFullDiskKeepsTheOldFile(1 << 20, 64 * 1024);  // past the buffer: a short write with no error
}

TEST(AtomicSave, AReadOnlyFolderKeepsTheOldFileAndSaysWhy) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("out.bin"));
    ASSERT_TRUE(writeFileAtomically(path, "old\n", nullptr));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    EXPECT_EXIT(
        {
            if (!testing::dropFileOverridePrivileges()) _exit(3);
            QString reason;
            const bool saved = writeFileAtomically(path, "new\n", &reason);
            fprintf(stderr, "reason: %s\n", qPrintable(reason));
            _exit(saved ? 1 : 0);
        },
        ::testing::ExitedWithCode(0), "reason: .*Permission denied");
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    EXPECT_EQ(contentOf(path), QByteArray("old\n"));
}

// A FIFO (what a script reading the CSV as it comes would give) and a device node are written into, not
// replaced by a plain file: as root, renaming over /dev/null would replace the device itself.
TEST(AtomicSave, APipeOrADeviceIsWrittenIntoAndStaysWhatItWas) {
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("pipe"));
    ASSERT_EQ(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    std::future<QByteArray> read = std::async(std::launch::async, [&] { return contentOf(fifo); });
    QString reason;
    EXPECT_TRUE(writeFileAtomically(fifo, pattern(100000), &reason)) << reason.toStdString();
    EXPECT_EQ(read.get(), pattern(100000));
    EXPECT_FALSE(QFileInfo(fifo).isFile());
    struct stat status {};
    ASSERT_EQ(stat(QFile::encodeName(fifo).constData(), &status), 0);
    EXPECT_TRUE(S_ISFIFO(status.st_mode));
    // A copy of /dev/null's node where this user may make one (root, as in CI), so the real one is never at risk.
    const QString null = dir.filePath(QStringLiteral("null"));
    if (mknod(QFile::encodeName(null).constData(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        EXPECT_TRUE(writeFileAtomically(null, "rows\n", &reason)) << reason.toStdString();
        ASSERT_EQ(stat(QFile::encodeName(null).constData(), &status), 0);
        EXPECT_TRUE(S_ISCHR(status.st_mode));
    }
}

// Without a reader the open would wait forever (a command froze on a mistyped path); the save waits two seconds
// for a reader, then says why it failed, and the pipe stays a pipe.
TEST(AtomicSave, ANamedPipeThatNoProgramReadsIsRefusedAfterAShortWait) {
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("pipe"));
    ASSERT_EQ(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QString reason;
    EXPECT_FALSE(writeFileAtomically(fifo, pattern(100), &reason));
    EXPECT_EQ(reason.toStdString(), "it is a named pipe that no program reads from (waited 2 s)");
    struct stat status {};
    ASSERT_EQ(stat(QFile::encodeName(fifo).constData(), &status), 0);
    EXPECT_TRUE(S_ISFIFO(status.st_mode));
}

// `--junit /dev/stdout > report.txt`: /dev/stdout leads to report.txt, which must keep what was printed before
// and get the new bytes after it, neither be renamed over nor truncated.
TEST(AtomicSave, TheProcesssOwnStdoutIsWrittenToWhereverItGoes) {
    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("report.txt"));
    std::fflush(stdout);
    const int saved = dup(STDOUT_FILENO);
    ASSERT_TRUE(std::freopen(QFile::encodeName(report).constData(), "w", stdout) != nullptr);
    std::fputs("the report\n", stdout);  // still in stdio's buffer: must come first
    QString reason;
    const bool written = writeFileAtomically(QStringLiteral("/dev/stdout"), "<xml/>\n", &reason);
    std::fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
    EXPECT_TRUE(written) << reason.toStdString();
    EXPECT_EQ(contentOf(report), QByteArray("the report\n<xml/>\n"));
}

// An output folder that cannot be made says why in the system's words, not just "cannot make the folder".
TEST(AtomicSave, AFolderThatCannotBeMadeSaysWhy) {
    QTemporaryDir dir;
    QString error;
    ASSERT_TRUE(makeFolder(dir.filePath(QStringLiteral("a/b/c")), &error)) << error.toStdString();
    EXPECT_TRUE(QFileInfo(dir.filePath(QStringLiteral("a/b/c"))).isDir());
    EXPECT_TRUE(makeFolder(dir.filePath(QStringLiteral("a/b/c")), &error));  // already there
    ASSERT_TRUE(writeFileAtomically(dir.filePath(QStringLiteral("file")), "x", &error));
    EXPECT_FALSE(makeFolder(dir.filePath(QStringLiteral("file")), &error));
    EXPECT_EQ(error, dir.filePath(QStringLiteral("file")) + QStringLiteral(": Not a directory"));
    EXPECT_FALSE(makeFolder(dir.filePath(QStringLiteral("file/sub")), &error));
    EXPECT_EQ(error, dir.filePath(QStringLiteral("file/sub")) + QStringLiteral(": Not a directory"));
}

}  // namespace
}  // namespace crawlerlab

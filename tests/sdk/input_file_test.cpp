// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The bounded reader every file a user names goes through (sdk/input_file.h): a device that never ends, a FIFO
// nobody writes to, a directory and a file beyond the limit are refused at once; a regular file, a pipe's data
// and standard input are read whole.
#include "sdk/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QBuffer>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include "sdk/world_file.h"

namespace crawlerlab {
namespace {

// An endless sequential device, as /dev/zero or a pipe that keeps going would be.
class Endless : public QIODevice {
public:
    Endless() { open(QIODevice::ReadOnly); }
    bool isSequential() const override { return true; }
    qint64 served = 0;

protected:
    qint64 readData(char* data, qint64 size) override {
        std::fill(data, data + size, 'x');
        served += size;
        return size;
    }
    qint64 writeData(const char*, qint64) override { return -1; }
};

TEST(InputFile, AnEndlessDeviceIsReadNoFurtherThanTheLimit) {
    Endless device;
    QString reason;
    EXPECT_FALSE(readAtMost(device, 1000000, &reason));
    EXPECT_EQ(reason, "it is larger than 1000000 bytes");
    EXPECT_LE(device.served, 1000000 + 64 * 1024);
}

TEST(InputFile, AFileOfExactlyTheLimitIsReadAndOneByteMoreIsNot) {
    QBuffer buffer;
    buffer.setData(QByteArray(4096, 'a'));
    buffer.open(QIODevice::ReadOnly);
    QString reason;
    EXPECT_EQ(readAtMost(buffer, 4096, &reason).value_or(QByteArray()).size(), 4096);
    buffer.seek(0);
    EXPECT_FALSE(readAtMost(buffer, 4095, &reason));
    EXPECT_EQ(reason, "it is larger than 4095 bytes");
    EXPECT_EQ(sizeText(256 * 1024 * 1024), "256 MB");
}

TEST(InputFile, DevicesFifosAndDirectoriesAreRefusedBeforeAnythingIsRead) {
    QTemporaryDir dir;
    const QString fifo = dir.filePath("fifo");
    ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QElapsedTimer t;
    t.start();
    QString reason;
    EXPECT_FALSE(readInputFile(fifo, 1024, &reason));  // opening it would wait for a writer forever
    EXPECT_EQ(reason, "it is a device or a pipe, not a regular file");
    EXPECT_FALSE(readInputFile("/dev/zero", 1024, &reason));
    EXPECT_EQ(reason, "it is a device or a pipe, not a regular file");
    EXPECT_FALSE(readInputFile(dir.path(), 1024, &reason));
    EXPECT_EQ(reason, "it is a directory, not a file");
    EXPECT_LT(t.elapsed(), 5000);
    // Through the world loader, as `crawlerlab-cli solve /dev/zero` meets it.
    EXPECT_FALSE(loadWorld("/dev/zero", &reason));
    EXPECT_EQ(reason, "/dev/zero: cannot read: it is a device or a pipe, not a regular file");
    EXPECT_FALSE(loadWorld(fifo, &reason));
    EXPECT_TRUE(reason.endsWith(": cannot read: it is a device or a pipe, not a regular file")) << reason.toStdString();
}

TEST(InputFile, ARegularFileIsReadWhole) {
    QTemporaryDir dir;
    QFile file(dir.filePath("a.txt"));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QByteArray(200000, 'b'));
    file.close();
    QString reason;
    const std::optional<QByteArray> text = readInputFile(file.fileName(), 200000, &reason);
    ASSERT_TRUE(text) << reason.toStdString();
    EXPECT_EQ(text->size(), 200000);
    EXPECT_FALSE(readInputFile(file.fileName(), 199999, &reason));
    EXPECT_FALSE(readInputFile(dir.filePath("missing"), 10, &reason));
    EXPECT_FALSE(reason.isEmpty());
    EXPECT_FALSE(readInputFile(QString(), 10, &reason));
    EXPECT_EQ(reason, "no file is named (the path is empty)");
}

}  // namespace
}  // namespace crawlerlab

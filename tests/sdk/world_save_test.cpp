// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// worldToJson() and saveWorld(): every preset survives a round trip, and a
// failed save leaves the old file as it was.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cstdio>
#include <limits>

#include "tests/support/file_faults.h"
#include "world_test_support.h"

namespace crawlerlab {
namespace {

TEST(WorldFileSave, EveryPresetRoundTripsThroughItsJson) {
    ASSERT_FALSE(presetNames().isEmpty());
    for (const QString& name : presetNames()) {
        const World w = testing::preset(name.toUtf8().constData());
        QString error;
        const std::optional<World> again = parseWorld(worldToJson(w), name, &error);
        ASSERT_TRUE(again.has_value()) << error.toStdString();
        EXPECT_TRUE(*again == w) << name.toStdString();
        EXPECT_EQ(worldToJson(*again), worldToJson(w)) << "the text is canonical";
    }
}

TEST(WorldFileSave, WrittenFloatsUseTheFewestDigitsThatReadBack) {
    const QByteArray text = worldToJson(testing::preset("aima-4x3"));
    EXPECT_TRUE(text.contains("[-0.04, -0.04, -0.04, 0]")) << text.constData();
    EXPECT_TRUE(text.contains("\"slip\": 0.2,"));
    EXPECT_TRUE(worldToJson(testing::preset("sutton-3.5")).contains("\"reward\": 10}")) << "not 1e+01";
}

TEST(WorldFileSave, PresetFilesAreInCanonicalForm) {
    for (const QString& name : presetNames()) {
        QFile file(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/worlds/") + name + QStringLiteral(".world.json"));
        ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << name.toStdString();
        EXPECT_EQ(file.readAll(), worldToJson(testing::preset(name.toUtf8().constData()))) << name.toStdString();
    }
}

TEST(WorldFileSave, SavedWorldReloadsEqual) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    World w = testing::preset("cliff");
    w.name = QStringLiteral("Cliff \"walking\", edited");
    w.reward(0, 5, core::Up) = -2.5f;
    w.wind.assign(static_cast<size_t>(w.cols), 0);
    w.wind[3] = 1;
    const QString path = dir.filePath(QStringLiteral("mine.world.json"));
    QString error;
    ASSERT_TRUE(saveWorld(w, path, &error)) << error.toStdString();
    const std::optional<World> again = loadWorld(path, &error);
    ASSERT_TRUE(again.has_value()) << error.toStdString();
    EXPECT_TRUE(*again == w);
}

TEST(WorldFileSave, WorldThatTheFormatCannotHoldIsNotSaved) {
    QTemporaryDir dir;
    World w = World::blank(2, 2);
    w.rewards[1] = std::numeric_limits<float>::quiet_NaN();
    QString error;
    EXPECT_FALSE(saveWorld(w, dir.filePath(QStringLiteral("nan.world.json")), &error));
    EXPECT_TRUE(error.contains(QLatin1String("rewards.down[0][0]: expected a number, got null")))
        << error.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("nan.world.json"))));
}

TEST(WorldFileSave, SaveIntoMissingDirectoryFailsWithAMessage) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("no/such/dir/w.world.json"));
    QString error;
    EXPECT_FALSE(saveWorld(World::blank(2, 2), path, &error));
    EXPECT_TRUE(error.startsWith(path + QStringLiteral(": cannot write: "))) << error.toStdString();
}

TEST(WorldFileSave, SaveIntoReadOnlyDirectoryFailsAndKeepsTheOldFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("old.world.json"));
    QString error;
    ASSERT_TRUE(saveWorld(testing::preset("flat"), path, &error)) << error.toStdString();
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    // In a child process, so that giving up privileges does not affect the other tests.
    EXPECT_EXIT(
        {
            if (!testing::dropFileOverridePrivileges()) _exit(3);
            QString message;
            const bool saved = saveWorld(testing::preset("rough"), path, &message);
            fprintf(stderr, "%s\n", qPrintable(message));
            _exit(!saved && message.startsWith(path + QStringLiteral(": cannot write: ")) ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "old.world.json: cannot write: ");
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const std::optional<World> still = loadWorld(path, &error);
    ASSERT_TRUE(still.has_value()) << error.toStdString();
    EXPECT_TRUE(*still == testing::preset("flat")) << "the old file is intact";
}

// A full disk: the world's text is a few kilobytes, the disk takes 64 bytes of it.
TEST(WorldFileSave, SaveOntoAFullDiskFailsSaysWhyAndKeepsTheOldFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("old.world.json"));
    QString error;
    ASSERT_TRUE(saveWorld(testing::preset("flat"), path, &error)) << error.toStdString();
    ASSERT_GT(worldToJson(testing::preset("rough")).size(), 64);
    EXPECT_EXIT(
        {
            if (!testing::simulateFullDiskAfter(64)) _exit(3);
            QString message;
            const bool saved = saveWorld(testing::preset("rough"), path, &message);
            testing::endFullDisk();
            fprintf(stderr, "%s\n", qPrintable(message));
            _exit(saved ? 1 : 0);
        },
        ::testing::ExitedWithCode(0), "old.world.json: cannot write: File too large");
    const std::optional<World> still = loadWorld(path, &error);
    ASSERT_TRUE(still.has_value()) << error.toStdString();
    EXPECT_TRUE(*still == testing::preset("flat")) << "the old file is intact";
    EXPECT_EQ(testing::filesIn(dir.path()), QStringList{QStringLiteral("old.world.json")}) << "no temporary file left";
}

}  // namespace
}  // namespace crawlerlab

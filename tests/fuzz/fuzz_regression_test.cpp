// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What the fuzzers found stays found: every seed and every regression input
// (the input of a crash, tests/data/fuzz-regressions/<target>) goes through
// its fuzz target's checks, which abort on a failure, and each bug found has
// its own test of the behaviour it should have had.
#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <cstdio>

#include "app/gui/session/session_file.h"
#include "fuzz/fuzz_targets.h"
#include "sdk/world_file.h"

namespace crawlerlab::fuzz::testing {
namespace {

const QString kSourceDir = QStringLiteral(CRAWLERLAB_SOURCE_DIR);

QByteArray readFile(const QString& path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return file.readAll();
}

QByteArray regression(const QString& target, const QString& name) {
    return readFile(kSourceDir + QStringLiteral("/tests/data/fuzz-regressions/") + target + QLatin1Char('/') + name);
}

/** Runs `check` over the seeds and the regression inputs of `target`; returns how many there were. */
int runInputs(const QString& target, void (*check)(const uint8_t*, size_t)) {
    int count = 0;
    for (const QString& folder : {QStringLiteral("/fuzz/corpus/"), QStringLiteral("/tests/data/fuzz-regressions/")}) {
        const QDir dir(kSourceDir + folder + target);
        for (const QString& name : dir.entryList(QDir::Files, QDir::Name)) {
            const QByteArray bytes = readFile(dir.filePath(name));
            // An abort ends the test binary: name the input first, so the log says which one it was.
            std::fprintf(stderr, "%s\n", dir.filePath(name).toUtf8().constData());
            check(reinterpret_cast<const uint8_t*>(bytes.constData()), static_cast<size_t>(bytes.size()));
            ++count;
        }
    }
    return count;
}

TEST(FuzzRegressions, EveryWorldFileInputPassesTheWorldTargetsChecks) {
    EXPECT_GE(runInputs(QStringLiteral("world_file"), worldFileOneInput), 30);
}

TEST(FuzzRegressions, EverySessionInputPassesTheSessionTargetsChecks) {
    EXPECT_GE(runInputs(QStringLiteral("session_file"), sessionFileOneInput), 10);
}

TEST(FuzzRegressions, EveryProtocolInputPassesTheProtocolTargetsChecks) {
    EXPECT_GE(runInputs(QStringLiteral("protocol"), protocolOneInput), 50);
}

TEST(FuzzRegressions, EveryServoBusInputPassesTheDynamixelTargetsChecks) {
    EXPECT_GE(runInputs(QStringLiteral("dynamixel"), dynamixelOneInput), 9);
}

// Found by the session fuzzer: worldToJson() converted a float reward to qint64 before checking its range.
TEST(FuzzRegressions, ARewardBeyondTheInt64RangeSavesAndReloadsExactly) {
    QString error;
    const auto world = parseWorld(regression("world_file", "reward-beyond-int64.world.json"), "w", &error);
    ASSERT_TRUE(world) << error.toStdString();
    ASSERT_EQ(world->reward(0, 0, core::Right), 9.3e18f);
    const auto reread = parseWorld(worldToJson(*world), "w", &error);
    ASSERT_TRUE(reread) << error.toStdString();
    EXPECT_EQ(reread->reward(0, 0, core::Right), 9.3e18f);
    EXPECT_EQ(reread->reward(0, 1, core::Right), -1e30f);
}

QString sessionError(const char* name) {
    QString error;
    EXPECT_FALSE(gui::parseSession(regression("session_file", name), "s", &error)) << name;
    return error;
}

// Found with the session target: counters and table entries beyond their C++ types converted undefined.
TEST(FuzzRegressions, SessionNumbersBeyondTheirTypesAreRefusedNamingTheField) {
    EXPECT_EQ(sessionError("seed-beyond-uint32.session.json"), "s: seed must be a whole number from 0 to 4294967295");
    EXPECT_EQ(sessionError("steps-beyond-int64.session.json"),
              "s: steps must be a whole number from 0 to 9007199254740992");
    EXPECT_EQ(sessionError("visited-beyond-uint8.session.json"),
              "s: tables.visited[1] must be a whole number from 0 to 15 (a set of actions)");
    EXPECT_EQ(sessionError("value-beyond-float.session.json"),
              "s: tables.values[1] must be a number (at most 3.4e38 in size)");
}

TEST(FuzzRegressions, TheLargestSessionNumbersLoadAndSaveBackUnchanged) {
    const QByteArray text = R"({"format": "crawlerlab.session", "version": 1, "environment": {"plugin": "g"},
        "algorithm": {"plugin": "a"}, "seed": 4294967295, "steps": 9007199254740992, "episodes": 0,
        "tables": {"visited": [15, 0], "values": [-3.4e38]}})";
    QString error;
    const auto session = gui::parseSession(text, "s", &error);
    ASSERT_TRUE(session) << error.toStdString();
    EXPECT_EQ(session->choice.seed, 4294967295u);
    EXPECT_EQ(session->steps, 9007199254740992LL);
    EXPECT_EQ(session->tables.visited, (std::vector<core::ActionMask>{15, 0}));
    const auto reread = gui::parseSession(gui::sessionToJson(*session), "s", &error);
    ASSERT_TRUE(reread) << error.toStdString();
    EXPECT_EQ(reread->choice.seed, 4294967295u);
    EXPECT_EQ(reread->steps, 9007199254740992LL);
    EXPECT_EQ(reread->tables.values, std::vector<core::Value>{-3.4e38f});
}

}  // namespace
}  // namespace crawlerlab::fuzz::testing

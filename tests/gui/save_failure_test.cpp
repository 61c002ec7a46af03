// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Saving from the window into a read-only folder or onto a full disk: the
// banner names the file and the reason, the world stays "modified", and the
// file on disk is the old one. Each fault is made in a child process
// (EXPECT_EXIT, re-executed so that it has the window's threads), which checks
// everything itself and says so in its exit code.
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QTemporaryDir>
#include <cstdio>

#include "app/gui/reports/exports.h"
#include "app/gui/session/session_file.h"
#include "app/gui/session/session_files.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"
#include "gui_test_support.h"
#include "sdk/world_file.h"
#include "tests/support/file_faults.h"

namespace crawlerlab::gui::testing {

namespace {
QByteArray contentOf(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The child's verdict: the banner on stderr for the parent's pattern, exit code 0 when all held.
[[noreturn]] void finish(bool ok, MainWindow& window, const QString& dir) {
    crawlerlab::testing::endFullDisk();
    std::fprintf(stderr, "banner: %s\n", qPrintable(window.errorBanner()->message()));
    QFile::setPermissions(dir, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QDir(dir).removeRecursively();  // _exit skips the QTemporaryDir's destructor
    _exit(ok ? 0 : 1);
}
}  // namespace

class SaveFailureTest : public GuiTest {
protected:
    void SetUp() override {
        GTEST_FLAG_SET(death_test_style, "threadsafe");
        GuiTest::SetUp();
        dir.setAutoRemove(true);
        ASSERT_TRUE(dir.isValid());
        ASSERT_TRUE(window->worldFiles()->saveTo(worldPath())) << window->errorBanner()->message().toStdString();
        oldWorld = contentOf(worldPath());
        window->worldDocument()->setReward(1, 1, core::Up, 6.5);
        ASSERT_TRUE(window->isWindowModified());
    }
    QString worldPath() const { return dir.filePath(QStringLiteral("old.world.json")); }
    // Saved, failed, still modified, the old bytes on disk.
    bool worldSaveFailedCleanly() {
        return !window->worldFiles()->save() && window->isWindowModified() && contentOf(worldPath()) == oldWorld &&
               window->worldDocument()->world().reward(1, 1, core::Up) == 6.5f &&
               window->worldDocument()->path() == worldPath();
    }

    QTemporaryDir dir;
    QByteArray oldWorld;
};

TEST_F(SaveFailureTest, SavingAWorldIntoAReadOnlyFolderSaysWhyAndKeepsEverything) {
    EXPECT_EXIT(
        {
            QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
            if (!crawlerlab::testing::dropFileOverridePrivileges()) _exit(3);
            finish(worldSaveFailedCleanly(), *window, dir.path());
        },
        ::testing::ExitedWithCode(0), "banner: .*/old.world.json: cannot write: .*Permission denied");
}

TEST_F(SaveFailureTest, SavingAWorldOntoAFullDiskSaysWhyAndKeepsEverything) {
    EXPECT_EXIT(
        {
            if (!crawlerlab::testing::simulateFullDiskAfter(64)) _exit(3);
            const bool ok =
                worldSaveFailedCleanly() && crawlerlab::testing::filesIn(dir.path()) == QStringList{"old.world.json"};
            finish(ok, *window, dir.path());
        },
        ::testing::ExitedWithCode(0), "banner: .*/old.world.json: cannot write: File too large");
}

TEST_F(SaveFailureTest, SavingASessionOntoAFullDiskSaysWhyAndKeepsTheOldSession) {
    const QString path = dir.filePath(QStringLiteral("old.session.json"));
    ASSERT_TRUE(window->sessionFiles()->saveTo(path));
    const QByteArray oldSession = contentOf(path);
    EXPECT_EXIT(
        {
            if (!crawlerlab::testing::simulateFullDiskAfter(64)) _exit(3);
            const bool ok =
                !window->sessionFiles()->saveTo(path) && contentOf(path) == oldSession && window->isWindowModified();
            finish(ok, *window, dir.path());
        },
        ::testing::ExitedWithCode(0), "banner: .*/old.session.json: cannot write \\(File too large\\)");
}

TEST_F(SaveFailureTest, ExportingTheValueTableOntoAFullDiskSaysWhyAndKeepsTheOldPicture) {
    const QString path = dir.filePath(QStringLiteral("table.png"));
    ASSERT_TRUE(window->exports()->exportValueTable(path));
    const QByteArray oldPicture = contentOf(path);
    EXPECT_EXIT(
        {
            if (!crawlerlab::testing::simulateFullDiskAfter(64)) _exit(3);
            const bool ok = !window->exports()->exportValueTable(path) && contentOf(path) == oldPicture;
            finish(ok, *window, dir.path());
        },
        ::testing::ExitedWithCode(0), "banner: .*/table.png: File too large");
}

// The charts go through app/charts (Qt Charts painted into SVG), the CSV through the metric log's writer.
TEST_F(SaveFailureTest, ExportingCurvesAndMetricsOntoAFullDiskSaysWhyAndKeepsTheOldFiles) {
    window->curvesDock()->show();
    runner().run(300);
    settle();
    const QString base = dir.filePath(QStringLiteral("curves"));
    const QString chart = base + QStringLiteral("-reward.svg"), csv = dir.filePath(QStringLiteral("steps.csv"));
    ASSERT_TRUE(window->exports()->exportCurves(base, QStringLiteral("svg")));
    ASSERT_TRUE(window->exports()->exportMetricsCsv(csv));
    const QByteArray oldChart = contentOf(chart), oldCsv = contentOf(csv);
    EXPECT_EXIT(
        {
            if (!crawlerlab::testing::simulateFullDiskAfter(64)) _exit(3);
            const bool chartKept =
                !window->exports()->exportCurves(base, QStringLiteral("svg")) && contentOf(chart) == oldChart;
            const QString chartMessage = window->errorBanner()->message();
            const bool csvKept = !window->exports()->exportMetricsCsv(csv) && contentOf(csv) == oldCsv;
            crawlerlab::testing::endFullDisk();
            std::fprintf(stderr, "chart: %s\n", qPrintable(chartMessage));
            finish(chartKept && csvKept, *window, dir.path());
        },
        ::testing::ExitedWithCode(0),
        "chart: .*/curves-reward.svg: File too large\nbanner: .*/steps.csv: File too large");
}

}  // namespace crawlerlab::gui::testing

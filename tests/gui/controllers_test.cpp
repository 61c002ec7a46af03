// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's controllers on their own, without a MainWindow: WorldFiles saves the document and recovers a
// crashed session's edits through the opener it is given, SessionFiles saves and restores a LearningSession,
// and Exports writes from the views it is given; each says what happened by its signals.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "app/gui/reports/exports.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/session/learning_session.h"
#include "app/gui/session/session_files.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"
#include "gui_test_support.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
AutosaveOrigin flatOrigin() {
    return {QStringLiteral("gridworld"), QStringLiteral("preset:flat")};
}

// An autosave as a crashed session leaves it: named after a process that has exited.
QString writeLeftAutosave(const QString& folder, const World& world) {
    QProcess done;
    done.start(QStringLiteral("true"));
    done.waitForStarted();
    const qint64 pid = done.processId();
    done.waitForFinished();
    const QJsonObject root{
        {"format", "crawlerlab.autosave"},   {"version", 1},
        {"environment", "gridworld"},        {"source", "preset:cliff"},
        {"saved_at", "2026-12-13T07:00:00"}, {"world", QJsonDocument::fromJson(worldToJson(world)).object()}};
    const QString path = QDir(folder).filePath(QStringLiteral("world-%1.autosave.json").arg(pid));
    QFile file(path);
    file.open(QIODevice::WriteOnly);
    file.write(QJsonDocument(root).toJson());
    return path;
}
}  // namespace

TEST(WorldFiles, SaveWritesTheDocumentAndSaysWhereOrWhyNot) {
    WorldDocument document;
    document.load(*loadWorld(QStringLiteral("preset:flat"), nullptr), QString());
    document.setReward(1, 2, core::Up, 3.5);
    WorldFiles files(document, flatOrigin, nullptr);
    QSignalSpy saved(&files, &WorldFiles::saved), status(&files, &WorldFiles::statusMessage),
        errors(&files, &WorldFiles::errorOccurred);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.world.json"));
    ASSERT_TRUE(files.saveTo(path));
    EXPECT_EQ(saved.size(), 1);
    EXPECT_EQ(saved.at(0).at(0).toString(), path);
    EXPECT_EQ(status.at(0).at(0).toString(), QStringLiteral("World saved to ") + path);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(*loadWorld(path, nullptr), document.world());

    const QString nowhere = dir.filePath(QStringLiteral("missing/edited.world.json"));
    EXPECT_FALSE(files.saveTo(nowhere));
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors.at(0).at(0).toString().startsWith(nowhere + QStringLiteral(": cannot write")))
        << errors.at(0).at(0).toString().toStdString();
    EXPECT_EQ(saved.size(), 1);
}

TEST(WorldFiles, RecoveryOpensTheWorldTheEditsCameFromAndReappliesThem) {
    World edited = *loadWorld(QStringLiteral("preset:cliff"), nullptr);
    edited.reward(1, 1, core::Up) = 9;
    QTemporaryDir dir;
    WorldDocument document;
    document.load(*loadWorld(QStringLiteral("preset:flat"), nullptr), QString());
    WorldFiles files(document, flatOrigin, nullptr);
    files.autosave()->setFolder(dir.path());
    QList<AutosaveOrigin> opened;
    bool opens = false;
    files.setOpener([&](const AutosaveOrigin& world) {
        opened.append(world);
        if (opens) document.load(*loadWorld(world.source, nullptr), QString());
        return opens;
    });
    QSignalSpy status(&files, &WorldFiles::statusMessage);

    // The opener fails (the run cannot start): nothing changes, and the autosave is offered again later.
    const QString left = writeLeftAutosave(dir.path(), edited);
    EXPECT_FALSE(files.offerRecovery(WorldFiles::RecoveryChoice::Recover));
    ASSERT_EQ(opened.size(), 1);
    EXPECT_EQ(opened[0].environmentId, "gridworld");
    EXPECT_EQ(opened[0].source, "preset:cliff");
    EXPECT_FALSE(document.isModified());
    EXPECT_TRUE(QFile::exists(left));

    opens = true;
    EXPECT_TRUE(files.offerRecovery(WorldFiles::RecoveryChoice::Recover));
    EXPECT_EQ(document.world(), edited);
    EXPECT_TRUE(document.isModified()) << "recovered edits are unsaved edits";
    EXPECT_FALSE(QFile::exists(left));
    EXPECT_EQ(status.last().at(0).toString(), "Recovered the unsaved world edits (autosaved 2026-12-13 07:00:00)");
}

TEST(SessionFiles, ASavedSessionRestoresTablesAndCountersInAnotherSession) {
    LearningSession session(QStringList{inTreePluginDir()});
    SessionChoice choice;
    choice.environmentParameters[QStringLiteral("world")] = QStringLiteral("preset:flat");
    QString error;
    ASSERT_TRUE(session.start(choice, &error)) << error.toStdString();
    session.runner().run(200);
    ASSERT_TRUE(session.runner().waitForIdle(10000));
    WorldDocument document;
    document.load(*session.model(), QString());
    SessionFiles files(session, document, nullptr);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("lesson.session.json"));
    ASSERT_TRUE(files.saveTo(path));

    LearningSession other(QStringList{inTreePluginDir()});
    WorldDocument otherDocument;
    SessionFiles otherFiles(other, otherDocument, nullptr);
    QSignalSpy errors(&otherFiles, &SessionFiles::errorOccurred);
    EXPECT_FALSE(otherFiles.read(dir.filePath(QStringLiteral("missing.session.json"))));
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors.at(0).at(0).toString().contains("missing.session.json"));

    const std::optional<SessionFile> file = otherFiles.read(path);
    ASSERT_TRUE(file);
    ASSERT_TRUE(other.start(file->choice, &error)) << error.toStdString();
    ASSERT_TRUE(otherFiles.restore(*file, path));
    EXPECT_EQ(other.earlierSteps(), 200);
    EXPECT_EQ(otherFiles.current().steps, 200) << "the counters go on from the saved session";
    EXPECT_EQ(other.runner().snapshot().agent.values, session.runner().snapshot().agent.values);
}

TEST(Exports, WritesWhatTheViewsShowAndNamesTheFileWhenItCannot) {
    LearningSession session(QStringList{inTreePluginDir()});
    SessionChoice choice;
    choice.environmentParameters[QStringLiteral("world")] = QStringLiteral("preset:flat");
    ASSERT_TRUE(session.start(choice, nullptr));
    session.runner().run(50);
    ASSERT_TRUE(session.runner().waitForIdle(10000));
    ValueTableView table;
    LearningCurvesPanel curves;
    Exports exports(session, table, curves);
    QSignalSpy errors(&exports, &Exports::errorOccurred);
    QTemporaryDir dir;

    const QString picture = dir.filePath(QStringLiteral("table.png"));
    // Given no table yet: nothing to paint, and the message says so.
    EXPECT_FALSE(exports.exportValueTable(picture));
    ASSERT_EQ(errors.size(), 1);
    EXPECT_EQ(errors.at(0).at(0).toString(), picture + ": the value table shows nothing yet");
    EXPECT_FALSE(QFile::exists(picture));
    // Given the run's table, never shown: exported at its content's size all the same (cropped, captioned).
    table.showSnapshot(session.runner().snapshot(), session.model(), 5, 5);
    ASSERT_TRUE(exports.exportValueTable(picture));
    EXPECT_FALSE(QImage(picture).isNull());
    errors.clear();

    const QString metrics = dir.filePath(QStringLiteral("metrics.csv"));
    ASSERT_TRUE(exports.exportMetricsCsv(metrics));
    QFile file(metrics);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll().trimmed().split('\n').size(), 51);  // the header and the 50 steps
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("metrics-episodes.csv"))));
}

}  // namespace crawlerlab::gui::testing

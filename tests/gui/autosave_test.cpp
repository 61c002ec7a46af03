// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Autosave and recovery of world edits: a session killed with SIGKILL while
// editing (the crash) leaves its edits in an autosave, and the next window
// recovers exactly those, as unsaved edits of the original file. A clean
// close, a save or a discard leaves no autosave behind.
#include <sys/wait.h>
#include <unistd.h>

#include <QAbstractButton>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <functional>

#include "app/gui/world/world_autosave.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"
#include "gui_test_support.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
// The edits of the crashed session, in this order; the last comes after its last autosave and is lost.
void firstEdits(WorldDocument& document) {
    document.setReward(0, 1, core::Right, 7.5);
    document.setCellKind(2, 2, core::CellKind::Wall);
}
void lastEdit(WorldDocument& document) {
    document.setReward(4, 4, core::Left, -3);
}

QString worldFileIn(const QString& folder) {
    return QDir(folder).filePath(QStringLiteral("crashed.world.json"));
}

QStringList autosavesIn(const QString& folder) {
    return QDir(folder).entryList({QStringLiteral("*.autosave.json")}, QDir::Files);
}

// The autosave of a process that is gone: one that has already exited, so the pid is free.
QString leftAutosaveName() {
    QProcess done;
    done.start(QStringLiteral("true"));
    done.waitForStarted();
    const qint64 pid = done.processId();  // 0 once it has finished
    done.waitForFinished();
    return QStringLiteral("world-%1.autosave.json").arg(pid);
}

// An autosave of the preset flat with one edit, as the process `writer` would have left it in `folder`.
void writeAutosaveOf(qint64 writer, const QString& folder) {
    World edited = *loadWorld(QStringLiteral("preset:flat"), nullptr);
    edited.reward(1, 1, core::Up) = 9;
    const QJsonObject root{
        {"format", "crawlerlab.autosave"},   {"version", 1},
        {"environment", "crawler-table"},    {"source", "preset:flat"},
        {"saved_at", "2026-12-18T14:00:00"}, {"world", QJsonDocument::fromJson(worldToJson(edited)).object()}};
    QFile file(QDir(folder).filePath(QStringLiteral("world-%1.autosave.json").arg(writer)));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(root).toJson());
}

// Answers the next modal question with the button `pick` finds in it; records the question's object name.
void answerWith(const std::function<QAbstractButton*(QMessageBox*)>& pick, QString* asked) {
    QTimer::singleShot(50, [pick, asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        *asked = box->objectName();
        if (QAbstractButton* button = pick(box)) button->click();
    });
}
void answerWith(const QString& text, QString* asked) {
    answerWith(
        [text](QMessageBox* box) -> QAbstractButton* {
            for (QAbstractButton* button : box->buttons())
                if (QString(button->text()).remove(QLatin1Char('&')) == text) return button;
            return nullptr;
        },
        asked);
}
void answerDiscard(QString* asked) {
    answerWith([](QMessageBox* box) { return box->button(QMessageBox::Discard); }, asked);
}
}  // namespace

int editUntilKilled(const QString& folder) {
    LearningSession session(QStringList{inTreePluginDir()});
    MainWindow window(session);
    window.worldFiles()->autosave()->setFolder(QDir(folder).filePath(QStringLiteral("autosave")));
    window.worldFiles()->autosave()->setDelays(50, 200);
    if (!window.startDefault(worldFileIn(folder), QStringLiteral("valueiteration"))) return 2;
    window.show();
    firstEdits(*window.worldDocument());
    if (!processUntil([&] { return QFile::exists(window.worldFiles()->autosave()->file()); }, 10000)) return 3;
    // From now on nothing is autosaved in time: the last edit is what a crash loses.
    window.worldFiles()->autosave()->setDelays(600000, 600000);
    lastEdit(*window.worldDocument());
    std::printf("edited\n");
    std::fflush(stdout);
    processFor(60000);
    return 4;  // not killed
}

TEST_F(GuiTest, ACrashedSessionsEditsAreRecoveredAsUnsavedEditsOfTheirFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = worldFileIn(dir.path());
    const World original = *loadWorld(QStringLiteral("preset:flat"), nullptr);
    ASSERT_TRUE(saveWorld(original, path, nullptr));

    // The crashing session: this test binary again (gui_test_main.cpp), killed with SIGKILL once it has edited.
    QProcess crashing;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("CRAWLERLAB_TEST_EDIT_UNTIL_KILLED"), dir.path());
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    crashing.setProcessEnvironment(environment);
    crashing.start(QApplication::applicationFilePath(), QStringList{});
    ASSERT_TRUE(crashing.waitForStarted());
    QByteArray output;
    ASSERT_TRUE(processUntil(
        [&] {
            output += crashing.readAllStandardOutput();
            return output.contains("edited") || crashing.state() == QProcess::NotRunning;
        },
        30000));
    ASSERT_EQ(crashing.state(), QProcess::Running) << "exit code " << crashing.exitCode();
    window->worldFiles()->autosave()->setFolder(QDir(dir.path()).filePath(QStringLiteral("autosave")));
    EXPECT_FALSE(window->worldFiles()->autosave()->findLeft()) << "a CrawlerLab that still runs has not crashed";
    crashing.kill();  // SIGKILL: no destructor, no close event, as in a crash
    ASSERT_TRUE(crashing.waitForFinished());
    const QString autosaveFolder = QDir(dir.path()).filePath(QStringLiteral("autosave"));
    ASSERT_EQ(autosavesIn(autosaveFolder).size(), 1);

    // The next window: the same edits, as the crashed session had them when it last autosaved.
    World expected = original;
    {
        WorldDocument replay;
        replay.load(original, path);
        firstEdits(replay);
        expected = replay.world();
    }
    window->worldFiles()->autosave()->setFolder(autosaveFolder);
    ASSERT_TRUE(window->worldFiles()->offerRecovery(WorldFiles::RecoveryChoice::Recover));
    EXPECT_EQ(window->worldDocument()->world(), expected);
    EXPECT_NE(window->worldDocument()->world(), original);
    EXPECT_EQ(*session->model(), expected) << "the run learns on the recovered world";
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_EQ(window->worldDocument()->path(), path);
    EXPECT_EQ(*loadWorld(path, nullptr), original) << "recovering does not write the world file";
    EXPECT_EQ(autosavesIn(autosaveFolder), QStringList{QFileInfo(window->worldFiles()->autosave()->file()).fileName()})
        << "the crashed session's autosave is this window's now";

    // Save writes where the world came from, and no autosave is left.
    ASSERT_TRUE(window->worldFiles()->save());
    EXPECT_EQ(*loadWorld(path, nullptr), expected);
    EXPECT_TRUE(autosavesIn(autosaveFolder).isEmpty());
}

TEST_F(GuiTest, EditsAreAutosavedAfterAPauseAndTheFileGoesWhenTheWorldIsSaved) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    window->worldFiles()->autosave()->setDelays(300, 5000);
    window->worldDocument()->setReward(1, 2, core::Up, 4.25);
    EXPECT_FALSE(QFile::exists(window->worldFiles()->autosave()->file())) << "not on every edit";
    ASSERT_TRUE(processUntil([&] { return QFile::exists(window->worldFiles()->autosave()->file()); }, 5000));
    QFile file(window->worldFiles()->autosave()->file());
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    EXPECT_EQ(root.value("format").toString(), "crawlerlab.autosave");
    EXPECT_EQ(root.value("source").toString(), "preset:flat");
    const std::optional<World> saved =
        parseWorld(QJsonDocument(root.value("world").toObject()).toJson(), "autosave", nullptr);
    ASSERT_TRUE(saved);
    EXPECT_EQ(*saved, window->worldDocument()->world());

    ASSERT_TRUE(window->worldFiles()->saveTo(dir.filePath("saved.world.json")));
    EXPECT_FALSE(QFile::exists(window->worldFiles()->autosave()->file()));
}

TEST_F(GuiTest, WhileEditsGoOnTheAutosaveIsWrittenAtMostEveryFewSeconds) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    window->worldFiles()->autosave()->setDelays(1000, 300);  // edits every 100 ms never leave a 1 s pause
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < 10 && !QFile::exists(window->worldFiles()->autosave()->file()); ++i) {
        window->worldDocument()->setReward(0, 0, core::Right, i + 1);
        processFor(100);
    }
    EXPECT_TRUE(QFile::exists(window->worldFiles()->autosave()->file()));
    EXPECT_LT(clock.elapsed(), 900);
}

TEST_F(GuiTest, UndoingBackToTheSavedWorldOrDiscardingRemovesTheAutosave) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    window->worldFiles()->autosave()->setDelays(10, 10);
    window->worldDocument()->setReward(3, 3, core::Down, 2);
    ASSERT_TRUE(processUntil([&] { return QFile::exists(window->worldFiles()->autosave()->file()); }, 5000));
    window->worldDocument()->undoStack()->undo();
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_FALSE(QFile::exists(window->worldFiles()->autosave()->file()));

    window->worldDocument()->setReward(3, 3, core::Down, 2);
    ASSERT_TRUE(processUntil([&] { return QFile::exists(window->worldFiles()->autosave()->file()); }, 5000));
    QString asked;
    answerDiscard(&asked);
    EXPECT_TRUE(window->openWorld("preset:cliff"));
    EXPECT_EQ(asked, "unsavedChangesPrompt");
    EXPECT_FALSE(QFile::exists(window->worldFiles()->autosave()->file()));
}

TEST_F(GuiTest, ACleanCloseLeavesNoAutosaveBehind) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    window->worldFiles()->autosave()->setDelays(10, 10);
    window->worldDocument()->setReward(2, 1, core::Left, -1.5);
    ASSERT_TRUE(processUntil([&] { return QFile::exists(window->worldFiles()->autosave()->file()); }, 5000));
    // Closing with unsaved edits asks; Discard closes the window normally.
    QString asked;
    answerDiscard(&asked);
    EXPECT_TRUE(window->close());
    EXPECT_EQ(asked, "unsavedChangesPrompt");
    EXPECT_TRUE(autosavesIn(dir.path()).isEmpty());
}

TEST_F(GuiTest, TheRecoveryQuestionOffersRecoverAndDiscard) {
    QTemporaryDir dir;
    World edited = *loadWorld(QStringLiteral("preset:cliff"), nullptr);
    edited.reward(1, 1, core::Up) = 9;
    const QJsonObject root{
        {"format", "crawlerlab.autosave"},   {"version", 1},
        {"environment", "gridworld"},        {"source", "preset:cliff"},
        {"saved_at", "2026-12-13T07:00:00"}, {"world", QJsonDocument::fromJson(worldToJson(edited)).object()}};
    const QString left = dir.filePath(leftAutosaveName());
    QFile file(left);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(root).toJson());
    file.close();
    window->worldFiles()->autosave()->setFolder(dir.path());

    // Asked, and answered Discard: the window keeps its world, the autosave is gone.
    QString asked;
    answerWith("Discard", &asked);
    EXPECT_FALSE(window->worldFiles()->offerRecovery());
    EXPECT_EQ(asked, "recoveryPrompt");
    EXPECT_FALSE(QFile::exists(left));
    EXPECT_EQ(session->rows(), 5);
    EXPECT_FALSE(window->isWindowModified());

    // Asked again for another one, and answered Recover: the preset's world with the edit, unsaved, no file.
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(root).toJson());
    file.close();
    answerWith("Recover", &asked);
    EXPECT_TRUE(window->worldFiles()->offerRecovery());
    EXPECT_EQ(window->worldDocument()->world(), edited);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_TRUE(window->worldDocument()->path().isEmpty()) << "a preset's edits are saved with Save As";
    EXPECT_FALSE(window->worldFiles()->offerRecovery(WorldFiles::RecoveryChoice::Recover))
        << "nothing is left to recover";
}

TEST_F(GuiTest, AnAutosaveOfARunningWindowIsNotOffered) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    window->worldFiles()->autosave()->setDelays(10, 10);
    window->worldDocument()->setReward(2, 1, core::Left, -1.5);
    ASSERT_TRUE(processUntil([&] { return QFile::exists(window->worldFiles()->autosave()->file()); }, 5000));
    EXPECT_FALSE(window->worldFiles()->autosave()->findLeft()) << "this process is alive: its autosave is no crash";
}

// Killed and not yet collected by its parent (a zombie), or its number given since to another program: either way
// the window that wrote the autosave is gone, and the next start offers it (it used to wait for a later start).
TEST_F(GuiTest, AnAutosaveIsOfferedWhenItsWriterIsAZombieOrItsNumberIsAnotherPrograms) {
    QTemporaryDir dir;
    window->worldFiles()->autosave()->setFolder(dir.path());
    const pid_t zombie = ::fork();
    if (zombie == 0) ::_exit(0);
    ASSERT_GT(zombie, 0);
    ASSERT_TRUE(processUntil(
        [&] {
            QFile stat(QStringLiteral("/proc/%1/stat").arg(zombie));
            return stat.open(QIODevice::ReadOnly) && stat.readAll().contains(") Z ");
        },
        5000));
    writeAutosaveOf(zombie, dir.path());
    EXPECT_TRUE(window->worldFiles()->autosave()->findLeft()) << "the writer was killed: a zombie runs no window";
    ::waitpid(zombie, nullptr, 0);
    QFile::remove(QDir(dir.path()).filePath(QStringLiteral("world-%1.autosave.json").arg(zombie)));

    QProcess other;
    other.start(QStringLiteral("sleep"), {QStringLiteral("30")});
    ASSERT_TRUE(other.waitForStarted());
    writeAutosaveOf(other.processId(), dir.path());
    EXPECT_TRUE(window->worldFiles()->autosave()->findLeft()) << "the writer's number is a sleep's now";
    other.kill();
    other.waitForFinished();
}

}  // namespace crawlerlab::gui::testing

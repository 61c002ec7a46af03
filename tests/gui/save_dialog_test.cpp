// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Save and export dialogs, opened with the keys a teacher presses: each starts with a name made from the world
// and the algorithm, in the folder saved into last (else the documents folder), never nameless in the folder the
// program was started from.
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "app/gui/world/save_places.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

namespace {
// What the next file dialog starts with, answered with `answer` (empty: Escape).
QString dialogStart(const std::function<void()>& open, const QString& answer = QString()) {
    QString start;
    whenDialogOpens([&](QWidget* dialog) {
        if (auto* files = qobject_cast<QFileDialog*>(dialog)) start = files->selectedFiles().value(0);
        if (answer.isEmpty())
            QTest::keyClick(dialog, Qt::Key_Escape);
        else
            answerFileDialog(dialog, answer);
    });
    open();
    return start;
}

// The menu open now, once it opened (a submenu opens a moment after its key).
QWidget* openMenu(QWidget* below = nullptr) {
    QWidget* menu = nullptr;
    processUntil(
        [&] {
            menu = QApplication::activePopupWidget();
            return menu && menu != below;
        },
        2000);
    return menu;
}

void fileMenu(MainWindow& window, Qt::Key entry, Qt::Key subEntry = Qt::Key_unknown) {
    // Back from the last dialog, the window takes the keys again.
    window.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F, Qt::AltModifier);
    QWidget* file = openMenu();
    ASSERT_TRUE(file);
    QTest::keyClick(file, entry);
    if (subEntry == Qt::Key_unknown) return;
    QWidget* sub = openMenu(file);
    ASSERT_TRUE(sub && sub != file);
    QTest::keyClick(sub, subEntry);
}
}  // namespace

TEST_F(GuiTest, SaveAndExportDialogsSuggestANameInTheFolderSavedIntoLast) {
    {
        QSettings settings = userSettings();
        settings.remove(QStringLiteral("files/saveFolder"));
    }
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QTemporaryDir dir;
    const QString saved = dir.filePath(QStringLiteral("my-rough.world.json"));
    const QString first =
        dialogStart([&] { QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier); }, saved);
    // A preset has no file: its name, in the documents folder (the home folder where there is none).
    EXPECT_EQ(QFileInfo(first).fileName(), QStringLiteral("flat-surface.world.json")) << first.toStdString();
    QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (!QFileInfo(documents).isDir()) documents = QDir::homePath();
    EXPECT_EQ(QFileInfo(first).absolutePath(), QFileInfo(documents).absoluteFilePath());
    ASSERT_TRUE(processUntil([&] { return QFileInfo::exists(saved); }, 5000)) << "the world was not saved";

    // Then the exports and the session start where the world went, named after it and the algorithm.
    const QString table = dialogStart([&] { fileMenu(*window, Qt::Key_E, Qt::Key_V); });
    EXPECT_EQ(table, dir.filePath(QStringLiteral("my-rough-valueiteration-value-table.png")));
    const QString curves = dialogStart([&] { fileMenu(*window, Qt::Key_E, Qt::Key_L); });
    EXPECT_EQ(curves, dir.filePath(QStringLiteral("my-rough-valueiteration-learning-curves.png")));
    const QString session = dialogStart([&] { fileMenu(*window, Qt::Key_I); });
    EXPECT_EQ(session, dir.filePath(QStringLiteral("my-rough-valueiteration.session.json")));
}

}  // namespace crawlerlab::gui::testing

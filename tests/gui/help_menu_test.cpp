// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Help ▸ User guide (F1) on a machine where no program opens Markdown files: the guide is shown in the window's
// own viewer, its text and pictures there, and its path to copy.
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QLabel>
#include <QMap>
#include <QRegularExpression>
#include <QStyle>
#include <QTableWidget>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>

#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, F1WithoutAProgramForMarkdownShowsTheGuideInTheWindowsOwnViewer) {
    // No xdg-open on the path: the desktop cannot open the file.
    const QByteArray path = qgetenv("PATH");
    qputenv("PATH", "/nonexistent");
    QString title, where, text;
    bool pictures = false;
    double widest = 0;
    whenDialogOpens([&](QWidget* dialog) {
        title = dialog->objectName();
        if (auto* label = dialog->findChild<QLabel*>(QStringLiteral("userGuidePath"))) where = label->text();
        if (auto* browser = dialog->findChild<QTextBrowser*>(QStringLiteral("userGuideText"))) {
            text = browser->toPlainText();
            pictures = browser->document()->toHtml().contains(QStringLiteral("images/"));
            // No scrolling sideways for a picture: the window's screenshot (1024 wide) is made as wide as the viewer.
            const QRegularExpression window(
                QStringLiteral("<img src=\"images/main-window.png\"[^>]* width=\"([0-9.]+)\""));
            widest = window.match(browser->document()->toHtml()).captured(1).toDouble();
        }
        QTest::keyClick(dialog, Qt::Key_Escape);
    });
    QTest::keyClick(window.get(), Qt::Key_F1);
    qputenv("PATH", path);
    EXPECT_EQ(title, "userGuideViewer");
    EXPECT_TRUE(where.endsWith(QStringLiteral("docs/user-guide.md"))) << where.toStdString();
    EXPECT_TRUE(text.startsWith(QStringLiteral("CrawlerLab user guide"))) << text.left(80).toStdString();
    EXPECT_GT(text.size(), 5000);
    EXPECT_TRUE(pictures) << "the guide's screenshots are not in the viewer";
    EXPECT_GT(widest, 0) << "the window's screenshot keeps its 1024 pixels";
    EXPECT_LE(widest, 700) << "the window's screenshot is wider than its viewer";
}

// Help ▸ Keyboard shortcuts, opened from the menu with keys: every action's name whole, and only keys a keyboard has
// (Undo is Ctrl+Z, not "Ctrl+Z, F14", X11's alias for a Sun keyboard's Undo key).
TEST_F(GuiTest, TheShortcutsListShowsWholeNamesAndTheKeysAUserPresses) {
    // Undo's keys as X11's key scheme gives them (this test's offscreen platform has another scheme).
    QAction* undo = nullptr;
    for (QAction* action : window->findChildren<QAction*>())
        if (action->text().remove('&') == QStringLiteral("Undo") && !action->shortcuts().isEmpty()) undo = action;
    ASSERT_TRUE(undo);
    undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z), QKeySequence(Qt::Key_F14)});
    window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    QMap<QString, QString> keys;
    QStringList cut;
    whenDialogOpens([&](QWidget* dialog) {
        auto* table = dialog->findChild<QTableWidget*>();
        if (table) {
            for (int row = 0; row < table->rowCount(); ++row) {
                const QString name = table->item(row, 0)->text();
                keys[name] = table->item(row, 1)->text();
                const int needed = table->fontMetrics().horizontalAdvance(name) +
                                   2 * table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin);
                if (table->columnWidth(0) < needed) cut << name;
            }
        }
        QTest::keyClick(dialog, Qt::Key_Escape);
    });
    QTest::keyClick(window.get(), Qt::Key_H, Qt::AltModifier);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_K);
    ASSERT_FALSE(keys.isEmpty()) << "no shortcuts dialog";
    EXPECT_EQ(keys.value(QStringLiteral("Undo")), QStringLiteral("Ctrl+Z"));
    EXPECT_EQ(keys.value(QStringLiteral("Open world file…")), QStringLiteral("Ctrl+O"));
    for (const QString& key : keys) EXPECT_FALSE(key.contains(QStringLiteral("F14"))) << key.toStdString();
    EXPECT_TRUE(cut.isEmpty()) << cut.join(", ").toStdString();
}

}  // namespace crawlerlab::gui::testing

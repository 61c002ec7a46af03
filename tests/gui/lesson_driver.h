// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A teacher's hands on the window: clicks on the buttons, menus and list entries a person sees, keys typed into
// the focused field, answers to the dialogs that open. Widgets are found as a person finds them, by their
// visible text (in the window's language) or by their name; nothing calls a slot.
#include <gtest/gtest.h>

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <functional>

namespace crawlerlab::gui::testing {

/** `source` of `context` in the window's language: the text a person reads on the screen. */
inline QString shown(const char* context, const char* source) {
    return QCoreApplication::translate(context, source);
}

/** Without the & of the keyboard mnemonic. */
inline QString plain(QString text) {
    return text.remove(QLatin1Char('&'));
}

/** Turns the event loop until `done` or `timeoutMs`; returns `done()`. */
inline bool waitFor(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeoutMs) QTest::qWait(5);
    return done();
}

/** The visible button of `root` whose text reads `text`; null when none. */
inline QAbstractButton* buttonNamed(QWidget& root, const QString& text) {
    for (QAbstractButton* button : root.findChildren<QAbstractButton*>())
        if (button->isVisible() && plain(button->text()) == plain(text)) return button;
    return nullptr;
}

/** Clicks the button reading `text`; fails the test when there is none or it is disabled. */
inline void click(QWidget& root, const QString& text) {
    QAbstractButton* button = buttonNamed(root, text);
    ASSERT_TRUE(button) << "no button \"" << text.toStdString() << "\"";
    ASSERT_TRUE(button->isEnabled()) << "\"" << text.toStdString() << "\" is disabled";
    QTest::mouseClick(button, Qt::LeftButton);
}

/** Opens `box`'s list with a click and clicks the entry whose data is `data` (or whose text is, when no data). */
inline void choose(QComboBox* box, const QVariant& data) {
    ASSERT_TRUE(box);
    int index = box->findData(data);
    if (index < 0) index = box->findText(data.toString());
    ASSERT_GE(index, 0) << "no entry " << data.toString().toStdString();
    QTest::mouseClick(box, Qt::LeftButton);
    QAbstractItemView* list = box->view();
    ASSERT_TRUE(waitFor([&] { return list->isVisible(); }, 3000)) << "the list did not open";
    // A list ignores a release within a double-click time of its opening (the release of the opening click).
    QTest::qWait(QApplication::doubleClickInterval() + 50);
    const QModelIndex entry = list->model()->index(index, box->modelColumn(), list->rootIndex());
    list->scrollTo(entry);
    const QPoint at = list->visualRect(entry).center();
    // A view's item is chosen on release, after a press on it. On a loaded machine the list may still take the
    // release for its opening click's: a person then clicks again.
    for (int attempt = 0; attempt < 3 && list->isVisible(); ++attempt) {
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, at);
        waitFor([&] { return !list->isVisible(); }, 1000);
    }
    ASSERT_FALSE(list->isVisible()) << "the list did not take the click on " << data.toString().toStdString();
}

/** Selects what is in `field` and types `text` over it, then Enter. */
inline void typeInto(QWidget* field, const QString& text) {
    ASSERT_TRUE(field);
    QTest::mouseClick(field, Qt::LeftButton);
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
}

/** The menu bar's menu whose title reads `title`. */
inline QMenu* menuNamed(QMainWindow& window, const QString& title) {
    for (QAction* action : window.menuBar()->actions())
        if (action->menu() && plain(action->text()) == plain(title)) return action->menu();
    return nullptr;
}

/** Opens the menu bar's `title` menu (and a submenu `sub`) and clicks its entry `entry`. */
inline void chooseMenu(QMainWindow& window, const QString& title, const QString& entry, const QString& sub = {}) {
    QMenu* menu = menuNamed(window, title);
    ASSERT_TRUE(menu) << "no menu " << title.toStdString();
    QTest::mouseClick(window.menuBar(), Qt::LeftButton, {},
                      window.menuBar()->actionGeometry(menu->menuAction()).center());
    ASSERT_TRUE(waitFor([&] { return menu->isVisible(); }, 3000));
    if (!sub.isEmpty()) {
        QMenu* inner = nullptr;
        for (QAction* a : menu->actions())
            if (a->menu() && plain(a->text()) == plain(sub)) inner = a->menu();
        ASSERT_TRUE(inner) << "no submenu " << sub.toStdString();
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(inner->menuAction()).center());
        ASSERT_TRUE(waitFor([&] { return inner->isVisible(); }, 3000));
        menu = inner;
    }
    for (QAction* action : menu->actions()) {
        if (plain(action->text()) != plain(entry)) continue;
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
        return;
    }
    FAIL() << "no entry " << entry.toStdString() << " in " << title.toStdString();
}

/**
 * Answers the next modal dialog when it opens (a file dialog, a question): `answer` gets it. The dialog is opened
 * by what the test does next, which blocks in its exec() until `answer` closes it.
 */
inline void whenDialogOpens(std::function<void(QWidget*)> answer) {
    auto* poll = new QTimer;
    poll->setInterval(10);
    QObject::connect(poll, &QTimer::timeout, [poll, answer] {
        QWidget* dialog = QApplication::activeModalWidget();
        if (!dialog || !dialog->isVisible()) return;
        poll->stop();
        poll->deleteLater();
        answer(dialog);
    });
    poll->start();
}

/**
 * Answers a file dialog with `path` as a person types it: the whole path and Enter, or else the folder, Enter (the
 * dialog goes there), the file's name, Enter. The name's completer lists the folder's files under the field once the
 * folder is read (a thread of the dialog's file model does, so the list may open at any moment); while it is open it
 * takes the keys, and a click beside it (on Save) only closes it, as it does for a person. So: Escape closes the list
 * when it is open, and Enter is given again until the dialog has done what it was asked.
 */
inline void answerFileDialog(QWidget* dialog, const QString& path) {
    auto* files = qobject_cast<QFileDialog*>(dialog);
    ASSERT_TRUE(files) << "not a file dialog: " << dialog->metaObject()->className();
    QLineEdit* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    ASSERT_TRUE(name);
    QAbstractItemView* list = name->completer() ? name->completer()->popup() : nullptr;
    const QFileInfo target(path);
    const auto enter = [&](const QString& text, const std::function<bool()>& done) {
        for (int attempt = 0; attempt < 10 && !done(); ++attempt) {
            name->setFocus();
            QTest::keyClick(name, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(name, text);
            QTest::qWait(100);
            if (list && list->isVisible()) {
                QTest::keyClick(list, Qt::Key_Escape);  // the list's: it has the keyboard while it is open
                waitFor([&] { return !list->isVisible(); }, 2000);
            }
            QTest::keyClick(name, Qt::Key_Return);
            if (waitFor(done, 300)) break;
            // Where Enter does not reach the dialog's default button (no window manager), its Save or Open.
            if (auto* buttons = files->findChild<QDialogButtonBox*>(QStringLiteral("buttonBox")))
                for (QAbstractButton* button : buttons->buttons())
                    if (buttons->buttonRole(button) == QDialogButtonBox::AcceptRole && button->isEnabled() &&
                        (!list || !list->isVisible()))
                        QTest::mouseClick(button, Qt::LeftButton);
            waitFor(done, 300);
        }
    };
    // The whole path first; where the list's choice has made it the bare name in another folder, the folder.
    for (int attempt = 0; attempt < 3 && files->isVisible(); ++attempt) {
        enter(path, [&] { return !files->isVisible() || name->text() != path; });
        if (!files->isVisible()) break;
        enter(target.absolutePath(), [&] { return files->directory().absolutePath() == target.absolutePath(); });
        if (files->directory().absolutePath() == target.absolutePath())
            enter(target.fileName(), [&] { return !files->isVisible(); });
    }
    ASSERT_FALSE(files->isVisible()) << "the file dialog did not take " << path.toStdString();
}

}  // namespace crawlerlab::gui::testing

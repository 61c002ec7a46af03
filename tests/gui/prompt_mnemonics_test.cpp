// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The questions the window asks (unsaved world edits, a run that would be discarded) can be answered from the
// keyboard in English and German: every button has its own Alt key, and pressing it gives that answer.
#include <QAbstractButton>
#include <QKeySequence>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSet>
#include <QTest>
#include <QTimer>
#include <functional>
#include <string>

#include "app/gui/run/run_commands.h"
#include "app/gui/world/world_document.h"
#include "gui_test_support.h"
#include "lesson_driver.h"
#include "sdk/translation.h"

namespace crawlerlab::gui::testing {
namespace {

class PromptMnemonics : public GuiTest, public ::testing::WithParamInterface<const char*> {
protected:
    void SetUp() override {
        ASSERT_EQ(installTranslations(QString::fromLatin1(GetParam())), QString::fromLatin1(GetParam()));
        GuiTest::SetUp();
        // The window has the keyboard, as for a person who has just used it: its prompts then get it too.
        window->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get(), 3000));
    }
    void TearDown() override {
        GuiTest::TearDown();
        removeTranslations();
    }
    static bool german() { return std::string(GetParam()) == "de"; }
    /**
     * When the next prompt opens: checks that each of its buttons has an Alt key of its own, then presses the
     * Alt key of the button `role` names (`answered` is that button's text).
     */
    void pressAltKeyOf(QMessageBox::ButtonRole role, QString* answered) {
        whenDialogOpens([role, answered](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            ASSERT_TRUE(box) << dialog->metaObject()->className();
            QSet<QKeySequence> keys;
            QKeySequence wanted;
            for (QAbstractButton* button : box->buttons()) {
                const QKeySequence key = QKeySequence::mnemonic(button->text());
                EXPECT_FALSE(key.isEmpty()) << "no Alt key: " << button->text().toStdString();
                EXPECT_FALSE(keys.contains(key)) << "a second " << key.toString().toStdString();
                keys.insert(key);
                if (box->buttonRole(button) == role) {
                    wanted = key;
                    *answered = plain(button->text());
                }
            }
            ASSERT_FALSE(wanted.isEmpty());
            // An Alt key is a shortcut of the active window: the prompt must have become it, as it does for a person.
            // (The offscreen platform sometimes leaves the main window active: asked again until the prompt is.)
            EXPECT_TRUE(processUntil(
                [box] {
                    box->activateWindow();
                    return box->isActiveWindow();
                },
                3000));
            QWidget* focus = QApplication::focusWidget();
            QTest::keySequence(focus && focus->window() == box ? focus : box, wanted);
            // A key that did nothing would leave the prompt open and the test blocked: closed, as Escape would.
            QTimer::singleShot(2000, box, [box] {
                if (box->isVisible()) box->done(QMessageBox::Cancel);
            });
        });
    }
};

TEST_P(PromptMnemonics, TheUnsavedEditsPromptIsAnsweredWithItsAltKeys) {
    window->worldDocument()->setReward(1, 1, core::Up, 5);
    QString answered;
    pressAltKeyOf(QMessageBox::DestructiveRole, &answered);
    EXPECT_TRUE(window->openWorld(QStringLiteral("preset:cliff"))) << "not discarded";
    EXPECT_EQ(answered, QString::fromUtf8(german() ? "Verwerfen" : "Discard"));
    EXPECT_FALSE(window->isWindowModified());
}

TEST_P(PromptMnemonics, TheDiscardRunPromptIsAnsweredWithItsAltKeys) {
    QTest::keyClick(window.get(), Qt::Key_Space);
    ASSERT_TRUE(runner().isLearning());
    QString answered;
    pressAltKeyOf(QMessageBox::RejectRole, &answered);
    EXPECT_FALSE(window->openWorld(QStringLiteral("preset:cliff")));
    EXPECT_EQ(answered, QString::fromUtf8(german() ? "Weiterlernen" : "Keep learning"));
    EXPECT_TRUE(runner().isLearning()) << "the run was to go on";
    EXPECT_EQ(session->rows(), 5);
    window->runCommands()->pause();
    settle();
}

// Alt+F, then a letter: each entry of a menu has a letter of its own ("Open session" and "Export" both took E,
// and E opened the session dialog instead of the export menu). Every menu of the menu bar, submenus too.
TEST_P(PromptMnemonics, EveryMenuEntryHasAnAltKeyOfItsOwn) {
    std::function<void(QMenu*)> check = [&](QMenu* menu) {
        QMap<QKeySequence, QString> keys;
        for (QAction* action : menu->actions()) {
            if (action->isSeparator() || !action->isVisible()) continue;
            const QKeySequence key = QKeySequence::mnemonic(action->text());
            if (key.isEmpty()) continue;
            EXPECT_FALSE(keys.contains(key))
                << plain(menu->title()).toStdString() << ": \"" << plain(action->text()).toStdString() << "\" and \""
                << keys.value(key).toStdString() << "\" share " << key.toString().toStdString();
            keys.insert(key, plain(action->text()));
            if (action->menu()) check(action->menu());
        }
    };
    for (QAction* top : window->menuBar()->actions())
        if (top->menu()) check(top->menu());
}

INSTANTIATE_TEST_SUITE_P(Languages, PromptMnemonics, ::testing::Values("en", "de"));

}  // namespace
}  // namespace crawlerlab::gui::testing

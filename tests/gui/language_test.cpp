// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window in German and in English: the translation is built into the SDK,
// found by installTranslations(), and reaches the menus, the run controls and
// the plugins' names and parameter labels; View > Language stores the choice.
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <memory>

#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/world/preset_names.h"
#include "gui_test_support.h"
#include "sdk/translation.h"
#include "sdk/world_file.h"

namespace crawlerlab::gui::testing {

namespace {
// The window is built after the translator is installed, as crawlerlab's main() does.
class LanguageTest : public ::testing::Test {
protected:
    void SetUp() override { QStandardPaths::setTestModeEnabled(true); }
    void TearDown() override {
        window.reset();
        session.reset();
        removeTranslations();
    }
    void openWindow() {
        session = std::make_unique<LearningSession>(QStringList{inTreePluginDir()});
        window = std::make_unique<MainWindow>(*session);
        ASSERT_TRUE(window->startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration")));
    }
    QStringList menuTitles() const {
        QStringList titles;
        for (QAction* menu : window->menuBar()->actions()) titles << menu->text();
        return titles;
    }
    QMenu* menu(const QString& title) const {
        for (QAction* action : window->menuBar()->actions())
            if (action->text() == title) return action->menu();
        return nullptr;
    }
    QStringList actionTexts(const QString& title) const {
        QStringList texts;
        if (QMenu* m = menu(title))
            for (QAction* action : m->actions()) texts << action->text();
        return texts;
    }
    bool agentEditorHasLabel(const QString& text) const {
        for (const QLabel* label : window->setupPanel()->agentEditor()->findChildren<QLabel*>())
            if (label->text() == text) return true;
        return false;
    }

    std::unique_ptr<LearningSession> session;
    std::unique_ptr<MainWindow> window;
};
}  // namespace

TEST_F(LanguageTest, GermanReachesMenusActionsAndPluginTexts) {
    ASSERT_EQ(installTranslations(QStringLiteral("de")), "de");
    openWindow();
    EXPECT_EQ(menuTitles(), QStringList({"&Datei", "&Bearbeiten", "&Lauf", "&Ansicht", "&Hilfe"}));
    EXPECT_TRUE(actionTexts("&Datei").contains("&Beenden")) << actionTexts("&Datei").join('|').toStdString();
    EXPECT_TRUE(actionTexts("&Ansicht").contains("&Q-Werte zeigen"));
    EXPECT_TRUE(actionTexts("&Ansicht").contains("&Sprache"));
    EXPECT_EQ(window->runControls()->runAction()->text(), "&Starten");
    EXPECT_EQ(window->runControls()->stepText(), "Schritt 0");
    // Texts from the SDK's plugins: the algorithm's name and its parameters' labels.
    const QList<QComboBox*> boxes = window->findChildren<QComboBox*>();
    QStringList names;
    for (const QComboBox* box : boxes)
        for (int i = 0; i < box->count(); ++i) names << box->itemText(i);
    EXPECT_TRUE(names.contains("Wertiteration")) << names.join('|').toStdString();
    EXPECT_TRUE(names.contains("Gitterwelt"));
    EXPECT_TRUE(agentEditorHasLabel("Diskontfaktor γ"));
    EXPECT_TRUE(agentEditorHasLabel("Erkundung ε"));
}

TEST_F(LanguageTest, EnglishIsTheDefaultAndAnUnknownLanguageIsRefused) {
    openWindow();  // no translator: what crawlerlab shows without a language, on an English or C locale
    EXPECT_EQ(menuTitles(), QStringList({"&File", "&Edit", "&Run", "&View", "&Help"}));
    EXPECT_EQ(window->runControls()->runAction()->text(), "&Run");
    EXPECT_TRUE(agentEditorHasLabel("Discount γ"));
    window.reset();
    session.reset();

    EXPECT_EQ(installTranslations(QStringLiteral("en")), "en");
    openWindow();
    EXPECT_EQ(menuTitles(), QStringList({"&File", "&Edit", "&Run", "&View", "&Help"}));

    QString error;
    EXPECT_EQ(installTranslations(QStringLiteral("xx"), &error), QString());
    EXPECT_EQ(error.toStdString(), "no translation for language 'xx' (available: en, de)");
    EXPECT_EQ(availableLanguages(), QStringList({"en", "de"}));
}

TEST_F(LanguageTest, TheLanguageMenuStoresTheChoiceForTheNextStart) {
    storeLanguage(QString());
    openWindow();
    QMenu* view = menu("&View");
    ASSERT_NE(view, nullptr);
    QMenu* languages = view->findChild<QMenu*>("languageMenu");
    ASSERT_NE(languages, nullptr);
    QStringList entries;
    for (QAction* action : languages->actions()) entries << action->text();
    EXPECT_EQ(entries, QStringList({"System language", "English", "Deutsch"}));
    EXPECT_TRUE(languages->actions().at(0)->isChecked());

    languages->actions().at(2)->trigger();
    EXPECT_EQ(storedLanguage(), "de");
    EXPECT_EQ(window->statusBar()->currentMessage(), "The language changes at the next start of CrawlerLab.");
    languages->actions().at(0)->trigger();
    EXPECT_EQ(storedLanguage(), "");
}

// The title bar names the preset in the window's language; every bundled preset has a German name.
TEST_F(LanguageTest, PresetNamesAreInTheWindowsLanguage) {
    ASSERT_EQ(installTranslations(QStringLiteral("de")), "de");
    openWindow();
    EXPECT_TRUE(window->windowTitle().startsWith(QString::fromUtf8("Flache Oberfläche")))
        << window->windowTitle().toStdString();
    for (const QString& preset : presetNames()) {
        QString error;
        const std::optional<World> world = loadWorld(QStringLiteral("preset:") + preset, &error);
        ASSERT_TRUE(world) << error.toStdString();
        EXPECT_NE(presetNameInLanguage(world->name), world->name) << preset.toStdString() << " has no German name";
    }
}

// Started with --language de while the stored choice is the system's: the menu ticks the language the window
// speaks, not "System language".
TEST_F(LanguageTest, TheLanguageMenuTicksTheLanguageGivenAtTheStart) {
    storeLanguage(QString());
    setLanguageArgument(QStringLiteral("de"));
    ASSERT_EQ(installTranslations(QStringLiteral("de")), "de");
    openWindow();
    setLanguageArgument(QString());
    QMenu* languages = menu("&Ansicht") ? menu("&Ansicht")->findChild<QMenu*>("languageMenu") : nullptr;
    ASSERT_NE(languages, nullptr);
    QStringList ticked;
    for (QAction* action : languages->actions())
        if (action->isChecked()) ticked << action->text();
    EXPECT_EQ(ticked, QStringList({"Deutsch"}));
    EXPECT_EQ(storedLanguage(), "") << "showing the start's language changed the stored choice";
}

}  // namespace crawlerlab::gui::testing

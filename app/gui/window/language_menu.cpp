// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/language_menu.h"

#include <QActionGroup>
#include <QCoreApplication>
#include <QLocale>
#include <QMenu>
#include <QSettings>

#include "app/gui/window/window_settings.h"
#include "sdk/translation.h"

namespace crawlerlab::gui {

namespace {
const QString kLanguageKey = QStringLiteral("ui/language");

// A language's name in that language, so a reader who does not understand the current one still finds theirs.
QString nativeName(const QString& code) {
    if (code == QLatin1String("en")) return QStringLiteral("English");  // Qt calls en "American English"
    const QString name = QLocale(code).nativeLanguageName();
    return name.isEmpty() ? code : name.left(1).toUpper() + name.mid(1);
}

// The --language of this start, which overrides the stored choice until the next start.
QString& languageOfThisStart() {
    static QString code;
    return code;
}

struct Text {
    Q_DECLARE_TR_FUNCTIONS(LanguageMenu)
};
}  // namespace

QString storedLanguage() {
    return userSettings().value(kLanguageKey).toString();
}

void setLanguageArgument(const QString& code) {
    languageOfThisStart() = code;
}

void storeLanguage(const QString& code) {
    QSettings s = userSettings();
    s.setValue(kLanguageKey, code);
    s.sync();
}

QMenu* createLanguageMenu(QWidget* parent, const std::function<void(const QString&)>& chosen) {
    auto* menu = new QMenu(Text::tr("&Language"), parent);
    menu->setObjectName(QStringLiteral("languageMenu"));
    menu->setToolTipsVisible(true);
    auto* group = new QActionGroup(menu);
    // The language the window speaks is ticked: --language's when it was given (a stored "System language"
    // ticked under a German window started with --language de said the window was not German).
    const QString stored = languageOfThisStart().isEmpty() ? storedLanguage() : languageOfThisStart();
    QStringList codes{QString()};
    codes += availableLanguages();
    for (const QString& code : codes) {
        QAction* action = menu->addAction(code.isEmpty() ? Text::tr("System language") : nativeName(code));
        action->setObjectName(QStringLiteral("language-") + (code.isEmpty() ? QStringLiteral("system") : code));
        action->setCheckable(true);
        action->setChecked(code == stored);
        action->setToolTip(Text::tr("Applies at the next start of CrawlerLab"));
        group->addAction(action);
        QObject::connect(action, &QAction::triggered, menu, [code, chosen] {
            storeLanguage(code);
            if (chosen) chosen(Text::tr("The language changes at the next start of CrawlerLab."));
        });
    }
    return menu;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/translation.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QList>
#include <QLocale>
#include <QTranslator>

namespace crawlerlab {

namespace {
// Where sdk/CMakeLists.txt puts the compiled .qm files.
const QString kResourceDirectory = QStringLiteral(":/crawlerlab/i18n");
const QString kPrefix = QStringLiteral("crawlerlab");

// The translators installed, parented to the application so they live as long as it does.
QList<QTranslator*>& installed() {
    static QList<QTranslator*> translators;
    return translators;
}

const QTranslator* install(const QLocale& locale, const QString& name, const QString& directory) {
    auto* translator = new QTranslator(QCoreApplication::instance());
    if (!translator->load(locale, name, QStringLiteral("_"), directory)) {
        delete translator;
        return nullptr;
    }
    QCoreApplication::installTranslator(translator);
    installed().append(translator);
    return translator;
}
}  // namespace

QStringList availableLanguages() {
    QStringList codes{QStringLiteral("en")};
    for (const QString& file : QDir(kResourceDirectory).entryList({kPrefix + QStringLiteral("_*.qm")}, QDir::Files))
        codes += file.mid(kPrefix.size() + 1).chopped(3);
    return codes;
}

namespace {
// The first of the user's languages (LANGUAGE=de:en, else LC_ALL, LC_MESSAGES, LANG) that CrawlerLab speaks,
// so LANGUAGE=en:de stays English; "C" and "POSIX" are English.
QString systemLanguage() {
    const QStringList available = availableLanguages();
    for (const QString& name : QLocale::system().uiLanguages()) {
        const QString code = QLocale(name).name().section(QLatin1Char('_'), 0, 0);
        if (available.contains(code)) return code;
    }
    return QStringLiteral("en");
}
}  // namespace

QString installTranslations(const QString& language, QString* error) {
    const QString code = language.trimmed().toLower();
    if (!code.isEmpty() && !availableLanguages().contains(code)) {
        if (error)
            *error = QCoreApplication::translate("Translation", "no translation for language '%1' (available: %2)")
                         .arg(language, availableLanguages().join(QStringLiteral(", ")));
        return {};
    }
    const QString chosen = code.isEmpty() ? systemLanguage() : code;
    // Numbers follow the language asked for (German "0,95"); the system's language keeps the system's formats.
    // Only texts for people use the default locale: files and JSON are written in the C locale.
    QLocale::setDefault(code.isEmpty() ? QLocale::system() : QLocale(chosen));
    if (chosen == QLatin1String("en")) return chosen;
    const QLocale locale(chosen);
    if (!install(locale, kPrefix, kResourceDirectory)) return QStringLiteral("en");
    install(locale, QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    // A serial port's own reason ("No such file or directory" of a port that is not there), shown by the robot panel.
    install(locale, QStringLiteral("qtserialport"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    return chosen;
}

void removeTranslations() {
    for (QTranslator* translator : installed()) {
        QCoreApplication::removeTranslator(translator);
        delete translator;
    }
    installed().clear();
    QLocale::setDefault(QLocale::system());
}

}  // namespace crawlerlab

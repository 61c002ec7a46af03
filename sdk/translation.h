// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The user interface's language, shared by crawlerlab and crawlerlab-cli: the
// translations (translations/crawlerlab_*.ts) travel inside the SDK library as
// Qt resources, so a language works from the build tree and from an install.
#include <QString>
#include <QStringList>

#include "sdk/sdk_export.h"

namespace crawlerlab {

/** The languages CrawlerLab speaks, as codes: "en" (the sources' own) and those with a translation, e.g. "de". */
CRAWLERLAB_SDK_EXPORT QStringList availableLanguages();

/**
 * Installs the translators for `language` into the running QCoreApplication:
 * CrawlerLab's own and, where Qt ships one, Qt's (the standard dialogs' buttons).
 * An empty `language` follows the system locale (LANGUAGE, LC_ALL, LC_MESSAGES,
 * LANG), falling back to English. Returns the code in use ("de", "en"). An
 * explicit code CrawlerLab has no translation for is an error: returns an empty
 * string and sets `error` to a line naming the code and the available ones.
 * Call once, after the application object exists and before any text is made.
 */
CRAWLERLAB_SDK_EXPORT QString installTranslations(const QString& language, QString* error = nullptr);

/** Removes what installTranslations() installed: the texts are English again (for tests that switch). */
CRAWLERLAB_SDK_EXPORT void removeTranslations();

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// View ▸ Language: System / English / Deutsch. The choice is stored in the
// user's settings and applies at the next start (the whole window is built
// from translated text once, so a live switch would have to rebuild it).
#include <QString>
#include <functional>

class QMenu;
class QWidget;

namespace crawlerlab::gui {

/** The stored language: "" (follow the system), "en" or "de". */
QString storedLanguage();
/** Stores `code` ("" for the system's language) for the next start. */
void storeLanguage(const QString& code);

/** The --language given at this start (empty: none): the menu ticks it rather than the stored choice. */
void setLanguageArgument(const QString& code);

/**
 * The language menu, its entry for the stored choice checked. Choosing an entry
 * stores it and calls `chosen` with a sentence saying when it applies.
 */
QMenu* createLanguageMenu(QWidget* parent, const std::function<void(const QString&)>& chosen);

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Text from files and plugins (a world's name, an experiment's labels, a plugin's name) on the terminal: a
// control character in it would move the cursor, change colours or split a line, and a bidirectional override
// would reorder what follows. Such characters are shown as escapes instead.
#include <QString>
#include <QStringList>

namespace crawlerlab::cli {

/** `text` with every control or bidirectional formatting character, line breaks too, written as \xHH or \uHHHH. */
QString displayText(const QString& text);

/** The same for a whole message: its line breaks and tabs stay, every other such character is escaped. */
QString terminalText(const QString& text);

/**
 * `message` with each of `arguments` that holds a line break or a tab (a file name) written as displayText()
 * shows it: terminalText() keeps a message's own lines, but a name must not split the line that names it.
 */
QString withArgumentsShown(QString message, const QStringList& arguments);

}  // namespace crawlerlab::cli

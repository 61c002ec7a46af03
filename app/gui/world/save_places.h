// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Where a save or export dialog starts: in the folder the user saved into last (remembered across starts), else
// the documents folder, with a file name suggested from what is saved ("my-rough.world.json",
// "flat-qlearning-value-table.png") rather than an empty name in the working folder.
#include <QSettings>
#include <QString>

namespace crawlerlab::gui {

class WorldDocument;

/** The user's settings file of CrawlerLab (~/.config/CrawlerLab/crawlerlab.conf on Linux). */
QSettings userSettings();

/** `fileName` in the folder saved into last, or in the documents folder (the home folder without one). */
QString suggestedSavePath(const QString& fileName);
/** Remembers the folder of `savedPath` for the next dialog (an empty path is ignored). */
void rememberSaveFolder(const QString& savedPath);

/** `text` as a file name's part: lower case, words joined by '-', no characters a file system minds. */
QString fileNamePart(const QString& text);
/**
 * The learning world's part of a suggested name: its file's name without ".world.json", else the preset of
 * `source` ("preset:flat" gives "flat"), else its own name; "world" when it has none.
 */
QString worldFileStem(const WorldDocument& document, const QString& source);

}  // namespace crawlerlab::gui

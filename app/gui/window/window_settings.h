// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the window remembers between starts, in the user's settings (~/.config/CrawlerLab/crawlerlab.conf on
// Linux, the same file as View > Language's choice): its geometry and the layout of its docks, the recently
// opened world and session files, and the serial ports typed into the robot panel.
#include <QByteArray>
#include <QSettings>
#include <QStringList>

#include "app/gui/world/save_places.h"

namespace crawlerlab::gui {

// userSettings(), the settings file, is the world room's (save_places.h): the save dialogs' folder is kept there too.

/** The files opened last, newest first, at most `limit`; names of files that are gone are dropped. */
QStringList recentFiles();
/** Puts `path` first in the recent files (once), keeping the newest `limit`. */
void addRecentFile(const QString& path, int limit = 8);
void clearRecentFiles();

/** The robot panel's typed ports, newest first. */
QStringList rememberedPorts();
void setRememberedPorts(const QStringList& ports);

/** The window's saved geometry and dock state (QMainWindow::saveGeometry, saveState); empty when none. */
QByteArray savedGeometry();
QByteArray savedLayout();
void saveWindowLayout(const QByteArray& geometry, const QByteArray& layout);
void forgetWindowLayout();

}  // namespace crawlerlab::gui

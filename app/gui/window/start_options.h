// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// `crawlerlab [--world W] [--algorithm ID] [--language CODE] [--screenshot DIR] [FILE]`.
#include <QString>
#include <QStringList>

namespace crawlerlab::gui {

struct StartOptions {
    QString world = QStringLiteral("preset:flat");  ///< a world file or preset:NAME ("crawler" and "flat" also work)
    QString algorithm = QStringLiteral("valueiteration");
    QString screenshotDirectory;  ///< when set: save the screenshots there and quit
    QString language;             ///< "de", "en"; empty: the stored choice, else the system's language
    QString file;                 ///< a world or session file to open; empty: none
    /// --help-all: its text lists Qt's own options, which only a QApplication knows; main() makes one (offscreen,
    /// no display needed) and parses again, which prints that help and exits.
    bool helpWithQtOptions = false;
};

/**
 * The value of `--language CODE` or `--language=CODE` in `arguments`, empty
 * without one. Read before the translations are installed, so that the full
 * parse (and its --help) already speaks the chosen language.
 */
QString languageArgument(const QStringList& arguments);

/**
 * Reads the options from `arguments` (argv, program name first). Prints help,
 * the version or a usage error and exits, as command-line programs do; needs
 * only a QCoreApplication, so that all of it works without a display. Under a
 * QApplication, --help-all prints the help with Qt's options and exits (0; 1
 * when it cannot be written).
 */
StartOptions parseStartOptions(const QStringList& arguments);

}  // namespace crawlerlab::gui

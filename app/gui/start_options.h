// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// `crawlerlab [--world W] [--algorithm ID] [--screenshot DIR]`.
#include <QString>
#include <QStringList>

namespace crawlerlab::gui {

struct StartOptions {
    QString world = QStringLiteral("preset:flat");  ///< a world file or preset:NAME ("crawler" and "flat" also work)
    QString algorithm = QStringLiteral("valueiteration");
    QString screenshotDirectory;  ///< when set: save the screenshots there and quit
};

/**
 * Reads the options from `arguments` (argv, program name first). Prints help,
 * the version or a usage error and exits, as command-line programs do.
 */
StartOptions parseStartOptions(const QStringList& arguments);

}  // namespace crawlerlab::gui

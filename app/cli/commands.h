// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

#include <QStringList>

namespace crawlerlab::cli {

/** Each returns the process exit code; they throw UsageError for a bad command line. */
int solveCommand(const QStringList& args);
int evaluateCommand(const QStringList& args);
int learnCommand(const QStringList& args);
int pluginsCommand(const QStringList& args);
int tabulateCommand(const QStringList& args);
int robotCommand(const QStringList& args);
/** `render` paints with QPainter, so it makes its own QGuiApplication: main() hands it the raw command line. */
int renderMain(int argc, char** argv);
/** `experiment` draws Qt Charts, which need a QApplication: main() hands it the raw command line. */
int experimentMain(int argc, char** argv);

/** Prints `text` to stdout / stderr as UTF-8. */
/**
 * Installs the translations of `--language CODE` (taken off the command line by main()), else of the system
 * locale; call right after the application object exists. False, with the message printed, for an unknown code.
 */
bool applyLanguage();

void out(const QString& text);
void err(const QString& text);

}  // namespace crawlerlab::cli

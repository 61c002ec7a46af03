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
/** `robot flash ...` (robot_flash.cpp): robotCommand() hands it the arguments without the word `flash`. */
int robotFlashCommand(const QStringList& args);
/** `render` paints with QPainter: it runs in a QGuiApplication (command_table.cpp). */
int renderCommand(const QStringList& args);
/** `experiment` draws Qt Charts: it runs in a QApplication (command_table.cpp). */
int experimentCommand(const QStringList& args);
/** `grade`: an assignment's tests of one agent or a folder of submissions (docs/grading.md). */
int gradeCommand(const QStringList& args);
/** The grader's worker: runs one test's job in this process, started by `grade` only. */
int gradeWorkerCommand(const QStringList& args);

/** The code of --language as given on the command line, empty for the system's language. */
QString chosenLanguageCode();

/**
 * Installs the translations of `--language CODE` (taken off the command line by main()), else of the system
 * locale; call right after the application object exists. False, with the message printed, for an unknown code.
 */
bool applyLanguage();

/** Prints `text` to stdout / stderr as UTF-8. */
void out(const QString& text);
void err(const QString& text);
/** Why standard output could not be written (an errno), 0 while everything printed reached it. */
extern int outputError;
/**
 * Whether standard output can no longer be written: a write failed, or it is a pipe whose reader is gone. Checked
 * at a long command's progress lines, which then stop; with SIGPIPE at its default this does not return.
 */
bool standardOutputLost();

}  // namespace crawlerlab::cli

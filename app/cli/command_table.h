// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Every crawlerlab-cli command in one table: its name, its synopsis, the Qt application object it needs and its
// handler. The overall usage text, each command's --help and the "unknown command" message are all made from
// this table, so a new command cannot be missing from any of them.
#include <QString>
#include <QStringList>

namespace crawlerlab::cli {

/** The Qt application object a command needs before it runs. */
enum class Application {
    Core,     ///< QCoreApplication: no painting
    Gui,      ///< QGuiApplication: QPainter text and images (offscreen unless QT_QPA_PLATFORM is set)
    Widgets,  ///< QApplication: Qt Charts (offscreen unless QT_QPA_PLATFORM is set)
};

struct Command {
    const char* name;
    /** The options after the name, lines separated by '\n'; marked for translation in the "CrawlerLabCli" context. */
    const char* synopsis;
    Application application;
    /** Returns the exit code; throws UsageError for a bad command line. */
    int (*run)(const QStringList& args);
    /** Not in the usage (the grader's worker, which only the grader starts). */
    bool hidden = false;
    /**
     * It loads and runs plugins: it runs in a child process that plugin_supervisor.h watches (the grader has its
     * own workers).
     */
    bool runsPlugins = false;
};

/** The command called `name`, or null. */
const Command* findCommand(const QString& name);

/** Every command's synopsis, in the chosen language: what `crawlerlab-cli --help` prints. */
QString usageText();

/** `usage: crawlerlab-cli NAME SYNOPSIS`: what `crawlerlab-cli NAME --help` prints. */
QString commandUsage(const Command& command);

/** "crawlerlab-cli: unknown command ... (expected solve, evaluate, ...)", with every name of the table. */
QString unknownCommandMessage(const QString& name);

}  // namespace crawlerlab::cli

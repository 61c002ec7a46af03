// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "command_table.h"

#include <QCoreApplication>
#include <iterator>

#include "commands.h"

namespace crawlerlab::cli {

namespace {

const Command kCommands[] = {
    {"solve",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "WORLD [--gamma G] [--sweep sync|inplace] [--theta T] [--max-sweeps N] [--json]"),
     Application::Core, solveCommand},
    {"evaluate",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "WORLD [--policy random|FILE] [--gamma G] [--sweep sync|inplace] [--theta T]\n"
                       "[--max-sweeps N] [--json]"),
     Application::Core, evaluateCommand},
    {"learn",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "WORLD|crawler[:PRESET] [--algorithm ID|PLUGIN-FILE]\n"
                       "[--steps N | --episodes N] [--epsilon E] [--alpha A] [--gamma G] [--seed S]\n"
                       "[--set KEY=VALUE,...] [--csv FILE] [--window W] [--json] [--quiet]"),
     Application::Core, learnCommand, false, true},
    {"plugins", QT_TRANSLATE_NOOP("CrawlerLabCli", "[--json]"), Application::Core, pluginsCommand, false, true},
#ifdef CRAWLERLAB_CLI_PICTURES  // not in a build without the GUI (app/cli/CMakeLists.txt)
    {"render",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "crawler:SURFACE --frames DIR [--sheet FILE] [--steps N] [--gamma G]\n"
                       "[--frames-per-step K] [--size WxH] [--seed S]"),
     Application::Gui, renderCommand, false, true},
#endif
    {"tabulate", QT_TRANSLATE_NOOP("CrawlerLabCli", "WORLD --out FILE"), Application::Core, tabulateCommand, false, true},
#ifdef CRAWLERLAB_CLI_PICTURES
    {"experiment", QT_TRANSLATE_NOOP("CrawlerLabCli", "FILE --out DIR [--threads N] [--size WxH] [--quiet]"),
     Application::Widgets, experimentCommand, false, true},
#endif
    {"robot",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "--port P [--baud B] [--retries N] [--timeout MS] [--json] COMMAND\n"
                       "COMMAND: hello, status, start, stop, get [--out FILE], put FILE,\n"
                       "set gamma|epsilon|alpha|algorithm|exploration|seed VALUE, counter,\n"
                       "reset-counter, monitor [--seconds N], servos\n"
                       "or: flash --programmer ID [--port P] [--robot prototype|lab] [--grid 5x5|10x10]\n"
                       "[--image FILE.hex] [--no-fuses]"),
     Application::Core, robotCommand},
    {"grade",
     QT_TRANSLATE_NOOP("CrawlerLabCli",
                       "ASSIGNMENT --algorithm FILE | --submissions DIR [--summary FILE]\n"
                       "[--json] [--junit FILE]"),
     Application::Core, gradeCommand},
    {"grade-worker", "", Application::Core, gradeWorkerCommand, true},
};

const char* const kUsageFooter = QT_TRANSLATE_NOOP(
    "CrawlerLabCli",
    "crawler:carpet, table, snow and cs188 are the kinematic crawler; crawler:flat and rough its reward table.\n"
    "WORLD is a *.world.json file or preset:NAME (flat, rough, sutton-3.5, sutton-4.1, cliff, windy,\n"
    "aima-4x3, frozenlake-4x4, frozenlake-8x8).\n"
    "--language de|en, anywhere on the line, chooses the language (default: the system's).\n"
    "crawlerlab-cli COMMAND --help shows one command's usage; crawlerlab-cli --version the version.\n");

// The translation of a text marked with QT_TRANSLATE_NOOP("CrawlerLabCli", ...) above.
QString translated(const char* text) {
    return QCoreApplication::translate("CrawlerLabCli", text);
}

// The synopsis after `lead`, its continuation lines indented to where its first line starts.
QString synopsisLines(const Command& c, const QString& lead) {
    const QStringList lines = translated(c.synopsis).split(QLatin1Char('\n'));
    QString text = lead + lines.first() + QLatin1Char('\n');
    for (int i = 1; i < lines.size(); ++i)
        text += QString(lead.size(), QLatin1Char(' ')) + lines[i] + QLatin1Char('\n');
    return text;
}

}  // namespace

const Command* findCommand(const QString& name) {
    for (const Command& c : kCommands)
        if (name == QLatin1String(c.name)) return &c;
    return nullptr;
}

QString usageText() {
    // The names padded to the longest one and two spaces, so the synopses line up and every name stands apart
    // from its synopsis as an option from its text (help2man, which makes the manual page, reads it so).
    int width = 0;
    for (const Command& c : kCommands)
        if (!c.hidden) width = std::max(width, int(qstrlen(c.name)));
    QString text = QCoreApplication::translate("CrawlerLabCli", "usage:") + QLatin1Char('\n');
    for (const Command& c : kCommands)
        if (!c.hidden)
            text += synopsisLines(c, QStringLiteral("  crawlerlab-cli %1  ").arg(QLatin1String(c.name), -width));
    return text + translated(kUsageFooter);
}

QString commandUsage(const Command& command) {
    return synopsisLines(command, QCoreApplication::translate("CrawlerLabCli", "usage:") +
                                      QStringLiteral(" crawlerlab-cli %1 ").arg(QLatin1String(command.name)));
}

QString unknownCommandMessage(const QString& name) {
    QStringList names;
    for (const Command& c : kCommands)
        if (!c.hidden) names << QLatin1String(c.name);
    return QCoreApplication::translate("CrawlerLabCli", "crawlerlab-cli: unknown command \"%1\" (expected %2)\n")
        .arg(name, names.join(QStringLiteral(", ")));
}

}  // namespace crawlerlab::cli

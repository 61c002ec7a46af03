// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli: every result the GUI shows, headless (DESIGN.md, "Command line").
#include <QCoreApplication>
#include <cstdio>
#include <cstring>
#include <string>

#include "arguments.h"
#include "commands.h"
#include "sdk/translation.h"

using namespace crawlerlab::cli;

namespace {
const char* const kUsage = QT_TRANSLATE_NOOP(
    "CrawlerLabCli",
    "usage:\n"
    "  crawlerlab-cli solve    WORLD [--gamma G] [--sweep sync|inplace] [--theta T] [--max-sweeps N] [--json]\n"
    "  crawlerlab-cli evaluate WORLD [--policy random|FILE] [--gamma G] [--sweep sync|inplace] [--theta T]\n"
    "                          [--max-sweeps N] [--json]\n"
    "  crawlerlab-cli learn    WORLD|crawler[:PRESET] --algorithm ID|PLUGIN-FILE\n"
    "                          [--steps N | --episodes N] [--epsilon E] [--alpha A] [--gamma G] [--seed S]\n"
    "                          [--set KEY=VALUE,...] [--csv FILE] [--window W] [--json] [--quiet]\n"
    "  crawlerlab-cli plugins  [--json]\n"
    "  crawlerlab-cli render   crawler:SURFACE --frames DIR [--sheet FILE] [--steps N] [--gamma G]\n"
    "                          [--frames-per-step K] [--size WxH] [--seed S]\n"
    "  crawlerlab-cli tabulate WORLD --out FILE\n"
    "  crawlerlab-cli experiment FILE --out DIR [--threads N] [--size WxH] [--quiet]\n"
    "  crawlerlab-cli robot    --port P COMMAND (hello, status, start, stop, get, put, set, counter, ...)\n"
    "crawler:carpet, table, snow and cs188 are the kinematic crawler; crawler:flat and rough its reward table.\n"
    "WORLD is a *.world.json file or preset:NAME (flat, rough, sutton-3.5, sutton-4.1, cliff, windy,\n"
    "aima-4x3, frozenlake-4x4, frozenlake-8x8).\n"
    "--language de|en, anywhere on the line, chooses the language (default: the system's).\n");

std::string chosenLanguage;  // --language's value, empty for the system's language

// Takes `--language CODE` / `--language=CODE` off argv wherever it stands, so the commands never see it.
void takeLanguageOption(int& argc, char** argv) {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--language") == 0 && i + 1 < argc) {
            chosenLanguage = argv[++i];
        } else if (std::strncmp(argv[i], "--language=", 11) == 0) {
            chosenLanguage = argv[i] + 11;
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    argv[argc] = nullptr;
}
}  // namespace

namespace crawlerlab::cli {
bool applyLanguage() {
    QString error;
    if (!installTranslations(QString::fromStdString(chosenLanguage), &error).isEmpty()) return true;
    err(QStringLiteral("crawlerlab-cli: %1\n").arg(error));
    return false;
}

void out(const QString& text) {
    std::fputs(text.toUtf8().constData(), stdout);
    std::fflush(stdout);
}
void err(const QString& text) {
    std::fputs(text.toUtf8().constData(), stderr);
    std::fflush(stderr);
}
}  // namespace crawlerlab::cli

int main(int argc, char** argv) {
    takeLanguageOption(argc, argv);
    if (argc > 1 && std::strcmp(argv[1], "render") == 0) return renderMain(argc, argv);  // needs a QGuiApplication
    if (argc > 1 && std::strcmp(argv[1], "experiment") == 0) return experimentMain(argc, argv);  // a QApplication
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("crawlerlab-cli");
    if (!applyLanguage()) return 2;
    QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        out(QCoreApplication::translate("CrawlerLabCli", kUsage));
        return args.isEmpty() ? 2 : 0;
    }
    const QString command = args.takeFirst();
    try {
        if (command == "solve") return solveCommand(args);
        if (command == "evaluate") return evaluateCommand(args);
        if (command == "learn") return learnCommand(args);
        if (command == "plugins") return pluginsCommand(args);
        if (command == "tabulate") return tabulateCommand(args);
        if (command == "robot") return robotCommand(args);
        err(QCoreApplication::translate("CrawlerLabCli",
                                        "crawlerlab-cli: unknown command \"%1\" (expected solve, "
                                        "evaluate, learn, plugins, render, tabulate or experiment)\n")
                .arg(command));
        return 2;
    } catch (const UsageError& e) {
        err(QString("crawlerlab-cli %1: %2\n").arg(command, QString::fromStdString(e.what())));
        return 2;
    }
}

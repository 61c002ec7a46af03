// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/start_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>
#include <cstdlib>

#include "sdk/world_file.h"

namespace crawlerlab::gui {

namespace {
// The CLI's shorthands: "crawler:carpet|table|snow|cs188" the kinematic crawler (kept for the window to start),
// "crawler" and other "crawler:NAME" the reward-table crawler's preset, a bare preset name is that preset.
QString worldSource(const QString& world) {
    static const QStringList kKinematicSurfaces = {"carpet", "table", "snow", "cs188"};
    if (world == QLatin1String("crawler")) return QStringLiteral("preset:flat");
    if (world.startsWith(QLatin1String("crawler:")) && kKinematicSurfaces.contains(world.mid(8))) return world;
    if (world.startsWith(QLatin1String("crawler:"))) return QStringLiteral("preset:") + world.mid(8);
    if (presetNames().contains(world)) return QStringLiteral("preset:") + world;
    return world;
}

[[noreturn]] void refuseEmpty(const QCommandLineOption& option) {
    std::fprintf(stderr, "crawlerlab: %s\n",
                 qPrintable(QCoreApplication::translate("StartOptions", "--%1: the value is empty (an empty name?)")
                                .arg(option.names().constFirst())));
    std::exit(2);
}
}  // namespace

QString languageArgument(const QStringList& arguments) {
    for (int i = 1; i < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--language") && i + 1 < arguments.size()) return arguments[i + 1];
        if (arguments[i].startsWith(QLatin1String("--language="))) return arguments[i].mid(11);
    }
    return {};
}

StartOptions parseStartOptions(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("StartOptions",
                                    "The CrawlerLab workbench: value tables and policies of "
                                    "reinforcement learning on grid worlds and the Crawler."));
    const QCommandLineOption world(
        QStringLiteral("world"),
        QCoreApplication::translate(
            "StartOptions",
            "The world: a *.world.json file, preset:NAME, or crawler:carpet|table|snow|cs188 for the kinematic "
            "crawler (default preset:flat)."),
        QStringLiteral("W"));
    const QCommandLineOption algorithm(
        QStringLiteral("algorithm"),
        QCoreApplication::translate(
            "StartOptions", "The algorithm plugin's id (default valueiteration), or a Python agent's .py file."),
        QStringLiteral("ID"));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("StartOptions", "Save screenshots of the window and views into DIR, then quit."),
        QStringLiteral("DIR"));
    const QCommandLineOption language(
        QStringLiteral("language"),
        QCoreApplication::translate("StartOptions",
                                    "The language of the window: de or en (default: the one chosen in View > "
                                    "Language, else the system's)."),
        QStringLiteral("CODE"));
    parser.addOptions({world, algorithm, screenshot, language});
    parser.addPositionalArgument(
        QStringLiteral("FILE"),
        QCoreApplication::translate("StartOptions",
                                    "A world file (*.world.json) or a session file (*.session.json) "
                                    "to open."),
        QStringLiteral("[FILE]"));
    // parse(), not process(): a wrong option is a usage error (exit 2, as for every CrawlerLab program), and help
    // or version text that cannot be written (a full disk) is a failure (exit 1), not a silent success.
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption version = parser.addVersionOption();
    if (!parser.parse(arguments)) {
        std::fprintf(stderr, "crawlerlab: %s\n%s\n", qPrintable(parser.errorText()),
                     qPrintable(QCoreApplication::translate("StartOptions", "Try 'crawlerlab --help'.")));
        std::exit(2);
    }
    // An empty --language would quietly mean the stored choice: refused, as by crawlerlab-cli, before anything
    // is printed in some language.
    if (parser.isSet(language) && parser.value(language).isEmpty()) refuseEmpty(language);
    const auto printAndExit = [](const QString& text) {
        std::fputs(qPrintable(text), stdout);
        std::exit(std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1);
    };
    if (parser.isSet(help)) {
        // The program's name, not the path it was started by (the manual page is made from this text).
        QString text = parser.helpText();
        if (!arguments.isEmpty()) text.replace(arguments.first(), QStringLiteral("crawlerlab"));
        // The manual page's EXIT STATUS is made from this block (packaging/man/exit_status.cmake).
        text += QCoreApplication::translate(
            "StartOptions",
            "\nExit status:\n"
            "  0   the window was closed; --help or --version printed; --screenshot wrote its pictures\n"
            "  1   --help, --version or --screenshot could not write what it makes (a full disk)\n"
            "  2   a bad command line (an unknown option, a missing or empty value, more than one FILE), or a\n"
            "      world, FILE or algorithm that --screenshot cannot open\n");
        printAndExit(text);
    }
    if (parser.isSet(QStringLiteral("help-all"))) {
        StartOptions options;
        options.helpWithQtOptions = true;
        if (!QCoreApplication::instance()->inherits("QGuiApplication")) return options;
        // process() prints the help with the options of the QApplication and exits 0; output that could not be
        // written is a failure here too, checked as the process ends.
        std::atexit([] {
            if (std::fflush(stdout) != 0 || std::ferror(stdout)) std::_Exit(1);
        });
        parser.process(arguments);
    }
    if (parser.isSet(version))
        printAndExit(QCoreApplication::applicationName() + QLatin1Char(' ') + QCoreApplication::applicationVersion() +
                     QLatin1Char('\n'));
    if (parser.positionalArguments().size() > 1) {
        std::fprintf(stderr, "%s\n",
                     qPrintable(QCoreApplication::translate("StartOptions", "crawlerlab: one file at most, not %1")
                                    .arg(parser.positionalArguments().join(QStringLiteral(" ")))));
        std::exit(2);
    }

    // An empty name would be taken as no option at all (an empty --screenshot opened the window for good).
    for (const QCommandLineOption* named : {&world, &algorithm, &screenshot})
        if (parser.isSet(*named) && parser.value(*named).isEmpty()) refuseEmpty(*named);
    const QString file = parser.positionalArguments().value(0);
    if (parser.positionalArguments().size() == 1 && file.isEmpty()) {
        std::fprintf(stderr, "crawlerlab: %s\n",
                     qPrintable(QCoreApplication::translate("StartOptions", "the FILE is empty (an empty name?)")));
        std::exit(2);
    }
    if (file == QLatin1String("-")) {
        std::fprintf(stderr, "crawlerlab: %s\n",
                     qPrintable(QCoreApplication::translate(
                         "StartOptions", "-: the workbench reads no world from standard input; name its file")));
        std::exit(2);
    }

    StartOptions options;
    if (parser.isSet(world)) options.world = worldSource(parser.value(world));
    if (parser.isSet(algorithm)) options.algorithm = parser.value(algorithm);
    options.screenshotDirectory = parser.value(screenshot);
    options.language = parser.value(language);
    options.file = file;
    return options;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli: every result the GUI shows, headless (docs/cli.md). The commands are in command_table.cpp.
#include <QCoreApplication>
#ifdef CRAWLERLAB_CLI_PICTURES
#include <QApplication>
#endif
#include <poll.h>
#include <unistd.h>

#include <QGuiApplication>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "arguments.h"
#include "command_table.h"
#include "commands.h"
#include "plugin_supervisor.h"
#include "sdk/input_file.h"
#include "sdk/translation.h"
#include "terminal_text.h"

using namespace crawlerlab::cli;

namespace {
std::string chosenLanguage;         // --language's value, empty for the system's language
bool languageWithoutValue = false;  // a trailing --language, reported once translations can be chosen

// Takes `--language CODE` / `--language=CODE` off argv wherever it stands, so the commands never see it.
void takeLanguageOption(int& argc, char** argv) {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--language") == 0) {
            // `--language ""` is no language either (not "the system's").
            if (i + 1 < argc)
                chosenLanguage = argv[++i];
            else
                chosenLanguage.clear();
            languageWithoutValue = languageWithoutValue || chosenLanguage.empty();
        } else if (std::strncmp(argv[i], "--language=", 11) == 0) {
            chosenLanguage = argv[i] + 11;
            languageWithoutValue = languageWithoutValue || chosenLanguage.empty();
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    argv[argc] = nullptr;
}
}  // namespace

namespace crawlerlab::cli {
QString chosenLanguageCode() {
    return QString::fromStdString(chosenLanguage);
}

bool applyLanguage() {
    QString error;
    if (!installTranslations(QString::fromStdString(chosenLanguage), &error).isEmpty()) return true;
    err(QStringLiteral("crawlerlab-cli: %1\n").arg(error));
    return false;
}

// Why standard output could not be written (a full disk, a closed pipe with SIGPIPE ignored); 0 while it could.
int outputError = 0;

// Everything printed goes through here: no control character from a file or a plugin reaches the terminal.
void out(const QString& text) {
    if (std::fputs(terminalText(text).toUtf8().constData(), stdout) == EOF || std::fflush(stdout) != 0)
        if (!outputError) outputError = errno ? errno : EIO;
}
// A reader that went away (`| head -1`) is noticed at the command's next progress line, not after a long run that
// writes nothing to standard output until its end (`learn --csv -`): a pipe without a reader polls as an error.
// The command then ends as a failed write would end it: by SIGPIPE while that signal does its default, else with
// the error main() reports ("cannot write standard output: Broken pipe", exit code 1).
bool standardOutputLost() {
    if (outputError) return true;
    pollfd output = {STDOUT_FILENO, 0, 0};
    if (poll(&output, 1, 0) != 1 || !(output.revents & POLLERR)) return false;
    struct sigaction now = {};
    if (sigaction(SIGPIPE, nullptr, &now) == 0 && now.sa_handler == SIG_DFL) raise(SIGPIPE);  // blocked: pends
    outputError = EPIPE;
    return true;
}

void err(const QString& text) {
    std::fputs(terminalText(text).toUtf8().constData(), stderr);
    std::fflush(stderr);
}
}  // namespace crawlerlab::cli

namespace {
QtMessageHandler qtsOwnHandler = nullptr;

// Qt's GUI platform warns on every start where no desktop session made a runtime folder (a server, a root shell,
// CI): "QStandardPaths: XDG_RUNTIME_DIR not set". It picks a folder of its own and works; the line only buries
// the command's own one-line error above it. Every other message goes where Qt sends it.
void dropTheRuntimeFolderWarning(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
    qtsOwnHandler(type, context, message);
}
}  // namespace

// The application object the command needs: charts and painted text need a GUI platform, offscreen unless the user
// chose one, so that they work without a display.
std::unique_ptr<QCoreApplication> makeApplication(Application kind, int& argc, char** argv) {
    if (kind != Application::Core && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (!qtsOwnHandler) qtsOwnHandler = qInstallMessageHandler(dropTheRuntimeFolderWarning);
    std::unique_ptr<QCoreApplication> app;
    switch (kind) {
    case Application::Core: app = std::make_unique<QCoreApplication>(argc, argv); break;
    case Application::Gui: app = std::make_unique<QGuiApplication>(argc, argv); break;
#ifdef CRAWLERLAB_CLI_PICTURES
    case Application::Widgets: app = std::make_unique<QApplication>(argc, argv); break;
#else
    case Application::Widgets: app = std::make_unique<QGuiApplication>(argc, argv); break;
#endif
    }
    QCoreApplication::setApplicationName("crawlerlab-cli");
    return app;
}

bool isHelpOption(const char* arg) {
    return std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0;
}

// Help after a command: printed without the GUI platform the command itself may need (no display, no charts).
bool asksForCommandHelp(int argc, char** argv) {
    for (int i = 2; i < argc; ++i)
        if (isHelpOption(argv[i])) return true;
    return false;
}

// The first argument that is not UTF-8 (a file name in another encoding), or 0: Qt reads arguments and file names
// as UTF-8, so such a name would turn into another one that does not exist ("No such file").
int firstNonUtf8Argument(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray raw(argv[i]);
        if (QString::fromUtf8(raw).toUtf8() != raw) return i;
    }
    return 0;
}

namespace {
int runCommandLine(int argc, char** argv) {
    takeLanguageOption(argc, argv);
    const Command* command = argc > 1 ? findCommand(QString::fromLocal8Bit(argv[1])) : nullptr;
    const bool commandHelp = command && asksForCommandHelp(argc, argv);
    const auto app = makeApplication(command && !commandHelp ? command->application : Application::Core, argc, argv);
    if (!applyLanguage()) return 2;
    if (languageWithoutValue) {
        err(QCoreApplication::translate("CrawlerLabCli",
                                        "crawlerlab-cli: --language needs a language, e.g. "
                                        "--language de\n"));
        return 2;
    }
    if (const int bad = firstNonUtf8Argument(argc, argv)) {
        err(QCoreApplication::translate("CrawlerLabCli",
                                        "crawlerlab-cli: argument %1 (%2) is not UTF-8 text: CrawlerLab reads file "
                                        "names as UTF-8; rename the file\n")
                .arg(bad)
                .arg(QString::fromUtf8(argv[bad])));
        return 2;
    }
    QStringList args = QCoreApplication::arguments().mid(1);
    if (args.size() == 2 && args[0] == "help") args = {args[1], QStringLiteral("--help")};  // help COMMAND
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        out(usageText());
        return args.isEmpty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        out(QStringLiteral("crawlerlab-cli " CRAWLERLAB_VERSION "\n"));
        return 0;
    }
    const QString name = args.takeFirst();
    command = findCommand(name);
    if (!command) {
        err(unknownCommandMessage(name));
        return 2;
    }
    if (commandHelp || args.contains(QStringLiteral("--help")) || args.contains(QStringLiteral("-h"))) {
        out(commandUsage(*command));
        return 0;
    }
    // As after the program's name: `crawlerlab-cli solve --version` is no usage error.
    if (args.contains(QStringLiteral("--version"))) {
        out(QStringLiteral("crawlerlab-cli " CRAWLERLAB_VERSION "\n"));
        return 0;
    }
    if (command->runsPlugins && pluginCallTimeoutIsMistyped()) {
        err(QCoreApplication::translate("CrawlerLabCli",
                                        "crawlerlab-cli: CRAWLERLAB_PLUGIN_TIMEOUT=%1: expected a whole number of "
                                        "seconds from 1 to 86400\n")
                .arg(QString::fromLocal8Bit(qgetenv("CRAWLERLAB_PLUGIN_TIMEOUT"))));
        return 2;
    }
    try {
        return command->run(args);
    } catch (const UsageError& e) {
        err(QString("crawlerlab-cli %1: %2\n").arg(name, withArgumentsShown(QString::fromStdString(e.what()), args)));
        return 2;
    } catch (const RunFailure& e) {
        err(QString("crawlerlab-cli %1: %2\n").arg(name, withArgumentsShown(QString::fromStdString(e.what()), args)));
        return 1;
    }
}
}  // namespace

namespace {
const Command* watchedCommand = nullptr;  // the command run in a watched child, for the watcher's message

// Whether the command line's command runs plugins (the language option may stand before it).
bool commandRunsPlugins(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--language") == 0) {
            ++i;
            continue;
        }
        if (std::strncmp(argv[i], "--language=", 11) == 0) continue;
        const Command* command = findCommand(QString::fromLocal8Bit(argv[i]));
        if (!command || !command->runsPlugins) return false;
        watchedCommand = command;
        return true;
    }
    return false;
}

// For the watching process's message about a plugin that ended or froze the command: the language chosen.
void prepareMessages(int argc, char** argv) {
    static std::vector<char*> arguments;
    arguments.assign(argv, argv + argc + 1);
    int count = argc;
    takeLanguageOption(count, arguments.data());
    static const auto app = makeApplication(Application::Core, count, arguments.data());
    applyLanguage();
}

void reportPluginFailure(const QString& message) {
    err(QStringLiteral("crawlerlab-cli %1: %2\n").arg(QLatin1String(watchedCommand->name), message));
}

// An output that did not reach standard output is a run-time failure, whatever the command said (`> /dev/full`).
int runAndCheckOutput(int argc, char** argv) {
    const int status = runCommandLine(argc, argv);
    if (std::fflush(stdout) != 0 && !crawlerlab::cli::outputError) crawlerlab::cli::outputError = errno ? errno : EIO;
    if (crawlerlab::cli::outputError) {
        std::fprintf(stderr, "crawlerlab-cli: cannot write standard output: %s\n",
                     std::strerror(crawlerlab::cli::outputError));
        return status == 0 ? 1 : status;
    }
    return status;
}
}  // namespace

int main(int argc, char** argv) {
    crawlerlab::holdClosedStandardInput();  // before anything opens a file
    if (commandRunsPlugins(argc, argv))
        return runWatchingPlugins(argc, argv, runAndCheckOutput, prepareMessages, reportPluginFailure);
    return runAndCheckOutput(argc, argv);
}

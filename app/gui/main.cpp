// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab: the GUI workbench. With no arguments it opens the paper's
// classroom demo, the simulated crawler on the flat surface with value
// iteration, ready to press Run; `crawlerlab FILE` opens a world or session
// file in it.
#include <QApplication>
#include <QTimer>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "app/gui/session/learning_session.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/window/start_options.h"
#include "app/gui/world/world_files.h"
#include "sdk/atomic_save.h"
#include "sdk/translation.h"

namespace {
// A call that is still the same one after two seconds of the window being closed: calls return in microseconds.
bool aPluginCallNeverReturns(const crawlerlab::plugin_calls::LiveCall& call) {
    const std::uint32_t sequence = call.sequence.load();
    for (int i = 0; i < 40; ++i) {
        if (!call.inCall.load() || call.sequence.load() != sequence) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
}

void nameTheApplication() {
    QCoreApplication::setApplicationName(QStringLiteral("CrawlerLab"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CRAWLERLAB_VERSION));
}

// --language, else View > Language's stored choice, else the system's language.
bool translate(QString* error) {
    QString language = crawlerlab::gui::languageArgument(QCoreApplication::arguments());
    crawlerlab::gui::setLanguageArgument(language);
    if (language.isEmpty()) language = crawlerlab::gui::storedLanguage();
    return !crawlerlab::installTranslations(language, error).isEmpty();
}
// --help-all: Qt's own options are a QApplication's, which needs a platform but no display (offscreen). The
// program's name, not the path it was started by, heads the usage line, as in --help.
int printHelpWithQtOptions(int argc, char** argv) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    char name[] = "crawlerlab";
    std::vector<char*> arguments(argv, argv + argc);
    arguments[0] = name;
    arguments.push_back(nullptr);
    int count = argc;
    QApplication application(count, arguments.data());
    nameTheApplication();
    QString languageError;
    translate(&languageError);
    crawlerlab::gui::parseStartOptions(QCoreApplication::arguments());  // prints the help and exits
    return 0;
}

// What the window's banner says about a world, file or algorithm that could not be opened, on stderr too: a
// script (or a --screenshot run) sees it, not only the window.
void sayWhyNotOpened(const crawlerlab::gui::MainWindow& window, const QString& what) {
    QString why = window.errorBanner()->message().section(QLatin1Char('\n'), 0, 0);
    if (why.isEmpty()) why = QCoreApplication::translate("StartOptions", "%1: cannot be opened").arg(what);
    std::fprintf(stderr, "crawlerlab: %s\n", qPrintable(why));
}
}  // namespace

int main(int argc, char** argv) {
    // The options first, with Qt Core only: --help, --version and a wrong option need no display.
    crawlerlab::gui::StartOptions options;
    {
        QCoreApplication parsing(argc, argv);
        nameTheApplication();
        QString languageError;
        if (!translate(&languageError)) {
            std::fprintf(stderr, "crawlerlab: %s\n", qPrintable(languageError));
            return 2;
        }
        options = crawlerlab::gui::parseStartOptions(QCoreApplication::arguments());
        crawlerlab::removeTranslations();
    }
    if (options.helpWithQtOptions) return printHelpWithQtOptions(argc, argv);
    // Screenshots need no display: grab() renders the same on the offscreen platform (docs/images is made so).
    if (!options.screenshotDirectory.isEmpty() && !std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication application(argc, argv);
    nameTheApplication();
    QString languageError;
    translate(&languageError);

    crawlerlab::gui::LearningSession session;
    crawlerlab::gui::MainWindow window(session);
    const bool started = window.startDefault(options.world, options.algorithm);
    if (!started) sayWhyNotOpened(window, options.world);
    if (!options.screenshotDirectory.isEmpty()) {
        // Pictures of another world than the one asked for would pass for the right ones: a world, file or
        // algorithm that cannot be opened is a usage error (docs/cli.md), and nothing is written.
        if (!started) return 2;
        if (!options.file.isEmpty() && !window.openFile(options.file)) {
            sayWhyNotOpened(window, options.file);
            return 2;
        }
        crawlerlab::gui::ScreenshotWriter writer(window);
        QString error;
        QStringList made;  // a folder made here that a full disk left empty goes again
        if (!crawlerlab::makeFolder(options.screenshotDirectory, &error, &made) ||
            !writer.writeAll(options.screenshotDirectory, &error) ||
            !writer.writeReports(options.screenshotDirectory, &error)) {
            crawlerlab::removeEmptyFolders(made);
            std::fprintf(stderr, "crawlerlab: %s\n", qPrintable(error));
            return 1;
        }
        for (const QString& file : writer.written()) std::printf("%s\n", qPrintable(file));
        return 0;
    }
    window.restoreLayout();
    window.show();
    // A file named on the command line opens in the window, which shows why if it cannot.
    if (!options.file.isEmpty() && !window.openFile(options.file)) sayWhyNotOpened(window, options.file);
    // Edits autosaved by a session that crashed: asked once the window is up.
    QTimer::singleShot(0, &window, [&window] { window.worldFiles()->offerRecovery(); });
    const int code = QApplication::exec();
    if (aPluginCallNeverReturns(session.runner().liveCall())) {
        // The runner's thread is held by it (a Python agent that swallows its time limit's exception): the
        // session's end would wait for it for ever, a hidden process at full speed. The window has closed and
        // asked about unsaved work; nothing is left to lose.
        std::fflush(nullptr);
        std::_Exit(code);
    }
    return code;
}

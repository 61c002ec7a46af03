// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab: the GUI workbench. With no arguments it opens the paper's
// classroom demo, the simulated crawler on the flat surface with value
// iteration, ready to press Run; `crawlerlab FILE` opens a world or session
// file in it.
#include <QApplication>
#include <QTimer>
#include <cstdio>
#include <cstdlib>

#include "app/gui/session/learning_session.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/window/start_options.h"
#include "app/gui/world/world_files.h"
#include "sdk/translation.h"

namespace {
void nameTheApplication() {
    QCoreApplication::setApplicationName(QStringLiteral("CrawlerLab"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CRAWLERLAB_VERSION));
}

// --language, else View > Language's stored choice, else the system's language.
bool translate(QString* error) {
    QString language = crawlerlab::gui::languageArgument(QCoreApplication::arguments());
    if (language.isEmpty()) language = crawlerlab::gui::storedLanguage();
    return !crawlerlab::installTranslations(language, error).isEmpty();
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
    // Screenshots need no display: grab() renders the same on the offscreen platform (docs/images is made so).
    if (!options.screenshotDirectory.isEmpty() && !std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication application(argc, argv);
    nameTheApplication();
    QString languageError;
    translate(&languageError);

    crawlerlab::gui::LearningSession session;
    crawlerlab::gui::MainWindow window(session);
    window.startDefault(options.world, options.algorithm);
    if (!options.screenshotDirectory.isEmpty()) {
        crawlerlab::gui::ScreenshotWriter writer(window);
        QString error;
        if (!writer.writeAll(options.screenshotDirectory, &error) ||
            !writer.writeReports(options.screenshotDirectory, &error)) {
            std::fprintf(stderr, "crawlerlab: %s\n", qPrintable(error));
            return 1;
        }
        for (const QString& file : writer.written()) std::printf("%s\n", qPrintable(file));
        return 0;
    }
    window.restoreLayout();
    window.show();
    // A file named on the command line opens in the window, which shows why if it cannot.
    if (!options.file.isEmpty() && !window.openFile(options.file))
        std::fprintf(stderr, "crawlerlab: %s: cannot be opened (the window says why)\n", qPrintable(options.file));
    // Edits autosaved by a session that crashed: asked once the window is up.
    QTimer::singleShot(0, &window, [&window] { window.worldFiles()->offerRecovery(); });
    return QApplication::exec();
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab: the GUI workbench. With no arguments it opens the paper's
// classroom demo, the simulated crawler on the flat surface with value
// iteration, ready to press Run.
#include <QApplication>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "app/gui/session/learning_session.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/window/start_options.h"
#include "app/gui/world/world_files.h"
#include "sdk/translation.h"

int main(int argc, char** argv) {
    // Screenshots need no display: grab() renders the same on the offscreen platform (docs/images is made so).
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--screenshot", 12) == 0 && !std::getenv("QT_QPA_PLATFORM"))
            setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("CrawlerLab"));
    QApplication::setApplicationVersion(QStringLiteral(CRAWLERLAB_VERSION));
    // --language, else View > Language's stored choice, else the system's language.
    QString language = crawlerlab::gui::languageArgument(QApplication::arguments());
    if (language.isEmpty()) language = crawlerlab::gui::storedLanguage();
    QString languageError;
    if (crawlerlab::installTranslations(language, &languageError).isEmpty()) {
        std::fprintf(stderr, "crawlerlab: %s\n", qPrintable(languageError));
        return 2;
    }
    const crawlerlab::gui::StartOptions options = crawlerlab::gui::parseStartOptions(QApplication::arguments());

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
    window.resize(1280, 800);
    window.show();
    // Edits autosaved by a session that crashed: asked once the window is up.
    QTimer::singleShot(0, &window, [&window] { window.worldFiles()->offerRecovery(); });
    return QApplication::exec();
}

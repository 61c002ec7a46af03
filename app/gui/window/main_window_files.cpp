// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The controllers the window owns (world files, session files, exports) and what it does with their reports,
// and the File menu's world and session entries.
#include <QAction>
#include <QCloseEvent>
#include <QMenu>
#include <QSpinBox>
#include <QStatusBar>

#include "app/gui/reports/exports.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/session/session_files.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/main_window.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"

namespace crawlerlab::gui {

void MainWindow::buildControllers() {
    worldFiles_ = new WorldFiles(
        *document_,
        [this] {
            return AutosaveOrigin{session_.choice().environmentId,
                                  session_.choice().environmentParameters.value(worldKey()).toString()};
        },
        this);
    // A recovered world starts the run on the file (or preset) it was edited from.
    worldFiles_->setOpener([this](const AutosaveOrigin& origin) {
        SessionChoice start = session_.choice();
        start.environmentId = origin.environmentId;
        const bool table = origin.environmentId == QLatin1String("crawler-table");
        start.environmentParameters = {{table ? QStringLiteral("table") : QStringLiteral("world"), origin.source}};
        start.world.reset();
        return startWith(start);
    });
    connect(worldFiles_, &WorldFiles::saved, this, &MainWindow::onWorldSaved);
    sessionFiles_ = new SessionFiles(session_, *document_, this);
    exports_ = new Exports(session_, *valueTable_, *curves_, this);
    // Errors go to the banner (and the status bar), everything else to the status bar.
    connect(worldFiles_, &WorldFiles::errorOccurred, this, &MainWindow::showError);
    connect(worldFiles_, &WorldFiles::statusMessage, this, &MainWindow::showStatus);
    connect(sessionFiles_, &SessionFiles::errorOccurred, this, &MainWindow::showError);
    connect(sessionFiles_, &SessionFiles::statusMessage, this, &MainWindow::showStatus);
    connect(exports_, &Exports::errorOccurred, this, &MainWindow::showError);
    connect(exports_, &Exports::statusMessage, this, &MainWindow::showStatus);
}

void MainWindow::buildFileMenu(QMenu* file) {
    QAction* open = file->addAction(tr("&Open world file…"));
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = worldFiles_->askOpenPath();
        if (!path.isEmpty()) openWorld(path);
    });
    QAction* save = file->addAction(tr("&Save world"));
    save->setShortcut(QKeySequence::Save);
    connect(save, &QAction::triggered, worldFiles_, &WorldFiles::save);
    QAction* saveAs = file->addAction(tr("Save world &as…"));
    saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    connect(saveAs, &QAction::triggered, worldFiles_, &WorldFiles::saveAs);
    file->addSeparator();
    QAction* openSessionAction = file->addAction(tr("Open s&ession…"));
    connect(openSessionAction, &QAction::triggered, this, [this] {
        const QString path = sessionFiles_->askOpenPath();
        if (!path.isEmpty()) openSession(path);
    });
    QAction* saveSessionAction = file->addAction(tr("Save sess&ion…"));
    connect(saveSessionAction, &QAction::triggered, sessionFiles_, &SessionFiles::saveAs);
    addActions({open, save, saveAs});
}

void MainWindow::onWorldSaved(const QString& path) {
    // The run's world is that file now: a Reset reloads what was saved, and the chooser lists it.
    if (session_.choice().environmentId == QLatin1String("gridworld") ||
        session_.choice().environmentId == QLatin1String("crawler-table")) {
        session_.setWorldSource(worldKey(), path);
        if (worldKey() == QLatin1String("world")) setupPanel_->worldChooser()->setCurrentSource(path);
    }
    errorBanner_->dismiss();
    updateTitle();
}

bool MainWindow::openSession(const QString& path) {
    // Read and checked completely before anything changes: a broken file loses nothing.
    const std::optional<SessionFile> file = sessionFiles_->read(path);
    if (!file || !worldFiles_->maybeKeepEdits() || !startWith(file->choice)) return false;
    {
        QSignalBlocker quiet(setupPanel_->seedBox());
        setupPanel_->seedBox()->setValue(static_cast<int>(file->choice.seed));
    }
    const bool restored = sessionFiles_->restore(*file, path);
    refreshNow();
    return restored;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (worldFiles_->mayClose()) {
        event->accept();
    } else {
        event->ignore();
    }
}

}  // namespace crawlerlab::gui

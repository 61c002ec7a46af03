// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The File menu: world files (open, save, save as; atomic saves) and session
// files, and the question about unsaved world edits before they would be lost.
#include <QAction>
#include <QCloseEvent>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>

#include "app/gui/error_banner.h"
#include "app/gui/main_window.h"
#include "app/gui/session_file.h"
#include "app/gui/world_autosave.h"
#include "app/gui/world_chooser.h"
#include "app/gui/world_document.h"

namespace crawlerlab::gui {

namespace {
const QString kWorldFilter = QStringLiteral("*.world.json");
const QString kSessionFilter = QStringLiteral("*.session.json");
}  // namespace

void MainWindow::buildFileMenu(QMenu* file) {
    QAction* open = file->addAction(tr("&Open world file…"));
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open world file"), QString(), tr("World files (%1 *.json);;All files (*)").arg(kWorldFilter));
        if (!path.isEmpty()) openWorld(path);
    });
    QAction* save = file->addAction(tr("&Save world"));
    save->setShortcut(QKeySequence::Save);
    connect(save, &QAction::triggered, this, &MainWindow::saveWorld);
    QAction* saveAs = file->addAction(tr("Save world &as…"));
    saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    connect(saveAs, &QAction::triggered, this, &MainWindow::saveWorldAs);
    file->addSeparator();
    QAction* openSessionAction = file->addAction(tr("Open s&ession…"));
    connect(openSessionAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                          tr("Sessions (%1);;All files (*)").arg(kSessionFilter));
        if (!path.isEmpty()) openSession(path);
    });
    QAction* saveSessionAction = file->addAction(tr("Save sess&ion…"));
    connect(saveSessionAction, &QAction::triggered, this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save session"), QString(),
                                                    tr("Sessions (%1)").arg(kSessionFilter));
        if (path.isEmpty()) return;
        if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".session.json");
        saveSessionTo(path);
    });
    addActions({open, save, saveAs});
}

bool MainWindow::maybeKeepEdits() {
    if (!document_ || !document_->isModified()) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved world edits"),
                    tr("The world has edits that are not saved. Save them before they are lost?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChangesPrompt"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Save) return saveWorld();
    if (answer == QMessageBox::Discard) {
        // Discarded: the document is clean again, so the next question is about new edits only.
        document_->undoStack()->setClean();
        return true;
    }
    return false;
}

bool MainWindow::saveWorldTo(const QString& path) {
    QString error;
    if (!document_->save(path, &error)) {
        showError(error);
        return false;
    }
    // The run's world is that file now: a Reset reloads what was saved, and the chooser lists it.
    if (session_.choice().environmentId == QLatin1String("gridworld") ||
        session_.choice().environmentId == QLatin1String("crawler-table")) {
        session_.setWorldSource(worldKey(), path);
        if (worldKey() == QLatin1String("world")) worldChooser_->setCurrentSource(path);
    }
    errorBanner_->dismiss();
    updateTitle();
    statusBar()->showMessage(tr("World saved to %1").arg(path));
    return true;
}

bool MainWindow::saveWorld() {
    if (document_->path().isEmpty()) return saveWorldAs();
    return saveWorldTo(document_->path());
}

bool MainWindow::saveWorldAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save world"), document_->path(),
                                                tr("World files (%1)").arg(kWorldFilter));
    if (path.isEmpty()) return false;
    if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".world.json");
    return saveWorldTo(path);
}

SessionFile MainWindow::currentSession() const {
    SessionFile file;
    file.choice = session_.choice();
    // The world inline when it differs from what the parameters name (edited and not saved as a file).
    if (document_->isModified() || file.choice.world) file.choice.world = document_->world();
    const RunSnapshot snapshot = session_.runner().snapshot();
    file.steps = snapshot.steps + stepOffset_;
    file.episodes = snapshot.episodes + episodeOffset_;
    file.tables.values = snapshot.agent.values;
    file.tables.rewards = snapshot.agent.rewards;
    file.tables.q = snapshot.agent.q;
    file.tables.visited = snapshot.agent.visited;
    return file;
}

bool MainWindow::saveSessionTo(const QString& path) {
    QString error;
    if (!saveSession(currentSession(), path, &error)) {
        showError(error);
        return false;
    }
    statusBar()->showMessage(tr("Session saved to %1").arg(path));
    return true;
}

bool MainWindow::openSession(const QString& path) {
    QString error;
    // Read and checked completely before anything changes: a broken file loses nothing.
    const std::optional<SessionFile> file = loadSession(path, &error);
    if (!file) {
        showError(error);
        return false;
    }
    if (!maybeKeepEdits()) return false;
    if (!startWith(file->choice)) return false;
    {
        QSignalBlocker quiet(seed_);
        seed_->setValue(static_cast<int>(file->choice.seed));
    }
    bool restored = true;
    const AgentSnapshot& tables = file->tables;
    if (!tables.values.empty() || !tables.q.empty()) restored = session_.restoreTables(tables, &error);
    stepOffset_ = file->steps;
    episodeOffset_ = file->episodes;
    refreshNow();
    if (!restored) {
        showError(tr("%1: the setup is restored, but not the learned tables: %2").arg(path, error));
        return false;
    }
    statusBar()->showMessage(tr("Session %1 reopened at step %2").arg(path).arg(file->steps));
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (maybeKeepEdits()) {
        // A normal close: nothing is left to recover (the edits were saved or given up).
        autosave_->remove();
        event->accept();
    } else {
        event->ignore();
    }
}

}  // namespace crawlerlab::gui

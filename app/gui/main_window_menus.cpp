// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's menus and what the run controls do: the same actions sit in the
// Run menu and on the buttons under the value table, with one set of shortcuts.
#include <QAction>
#include <QDockWidget>
#include <QUndoStack>
#include <QApplication>
#include <QMenuBar>
#include <QSpinBox>
#include <QStatusBar>

#include "app/gui/language_menu.h"
#include "app/gui/main_window.h"
#include "app/gui/run_controls.h"
#include "app/gui/value_table_view.h"
#include "app/gui/world_document.h"

namespace crawlerlab::gui {

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    buildFileMenu(file);
    buildExportMenu(file);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    buildEditMenu();
    QMenu* run = menuBar()->addMenu(tr("&Run"));
    run->addActions(runControls_->actions());
    // addAction() on the window too, so the shortcuts work while the menu bar is hidden (a full-screen projector).
    addActions(runControls_->actions());
    connect(runControls_->nextAction(), &QAction::triggered, this, &MainWindow::nextStep);
    connect(runControls_->runAction(), &QAction::triggered, this, &MainWindow::runOrPause);
    connect(runControls_->fullSpeedAction(), &QAction::triggered, this, &MainWindow::runFullSpeed);
    connect(runControls_->pauseAction(), &QAction::triggered, this, &MainWindow::pause);
    connect(runControls_->resetAction(), &QAction::triggered, this, &MainWindow::resetRun);
    buildExperimentAction(run);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    showQAction_ = view->addAction(tr("Show &Q values"));
    showQAction_->setCheckable(true);
    showQAction_->setShortcut(Qt::Key_Q);
    showQAction_->setToolTip(tr("Four wedges per cell with Q(s,a), for algorithms that learn Q (Q-learning)"));
    showQAction_->setEnabled(false);
    addAction(showQAction_);
    connect(showQAction_, &QAction::toggled, valueTable_, &ValueTableView::setShowQ);
    connect(valueTable_, &ValueTableView::showQChanged, showQAction_, &QAction::setChecked);
    view->addSeparator();
    view->addAction(editorDock_->toggleViewAction());
    view->addAction(robotDock_->toggleViewAction());
    view->addAction(robotLinkDock_->toggleViewAction());
    view->addAction(curvesDock_->toggleViewAction());
    view->addSeparator();
    view->addMenu(createLanguageMenu(view, [this](const QString& when) { statusBar()->showMessage(when); }));
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
    QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    // Ctrl+Shift+Z everywhere, and Ctrl+Y where that is the platform's redo.
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    addActions({undo, redo});
}

void MainWindow::nextStep() {
    if (session_.runner().isRunning()) return;
    session_.runner().step();
}

void MainWindow::runTimed() {
    fullSpeed_ = false;
    session_.runner().runContinuously(runControls_->delayMs());
    showRunning(true);
    statusBar()->showMessage(tr("Running with %1 ms between steps").arg(runControls_->delayMs()));
}

void MainWindow::runOrPause() {
    if (session_.runner().isRunning()) {
        pause();
    } else {
        runTimed();
    }
}

void MainWindow::runFullSpeed() {
    fullSpeed_ = true;
    session_.runner().runContinuously(0);
    showRunning(true);
    statusBar()->showMessage(tr("Running at full speed"));
}

void MainWindow::showRunning(bool running) {
    // At once, not at the next frame: Pause must be usable the moment a run starts.
    runControls_->setRunning(running);
    shownRunning_ = running;
}

void MainWindow::pause() {
    fullSpeed_ = false;
    session_.runner().pause();
    statusBar()->showMessage(tr("Paused"));
}

void MainWindow::resetRun() {
    SessionChoice choice = session_.choice();
    choice.seed = static_cast<uint32_t>(seed_->value());
    if (startWith(choice)) statusBar()->showMessage(tr("Reset with seed %1: learning starts over").arg(choice.seed));
}

}  // namespace crawlerlab::gui

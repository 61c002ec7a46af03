// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's menus: the run controls' actions sit in the Run menu and on the
// buttons under the value table, with one set of shortcuts.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QUndoStack>

#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/window/main_window.h"
#include "app/gui/world/world_document.h"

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
    // Next, Run, Full speed and Pause are the run commands' (app/gui/run); Reset builds a new run.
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
    view->addMenu(createLanguageMenu(view, [this](const QString& when) { showStatus(when); }));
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

void MainWindow::resetRun() {
    SessionChoice choice = session_.choice();
    choice.seed = static_cast<uint32_t>(setupPanel_->seedBox()->value());
    if (startWith(choice)) statusBar()->showMessage(tr("Reset with seed %1: learning starts over").arg(choice.seed));
}

}  // namespace crawlerlab::gui

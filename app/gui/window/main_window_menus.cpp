// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's menus: the run controls' actions sit in the Run menu and on the buttons under the value table,
// with one set of shortcuts that no chooser can take (ShortcutGuard); the Edit menu's undo and redo, the View
// menu's views, docks, layout and language. Standard actions have the platform's standard keys.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QUndoStack>

#include "app/gui/run/run_controls.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/language_menu.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/shortcut_guard.h"
#include "app/gui/window/window_settings.h"
#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    buildFileMenu(file);
    buildExportMenu(file);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    buildEditMenu();
    QMenu* run = menuBar()->addMenu(tr("&Run"));
    run->addActions(runControls_->actions());
    // addAction() on the window too, so the shortcuts work while the menu bar is hidden (a full-screen projector).
    addActions(runControls_->actions());
    // Next, Run, Full speed and Pause are the run commands' (app/gui/run); Reset builds a new run.
    connect(runControls_->resetAction(), &QAction::triggered, this, &MainWindow::resetRun);
    buildExperimentAction(run);
    buildViewMenu();
    buildHelpMenu();

    // A disabled run key is taken, not passed to the focused chooser, and the status bar says why.
    QList<QAction*> guarded = runControls_->actions();
    guarded << showQAction_;
    shortcutGuard_ = new ShortcutGuard(*this, guarded);
    connect(shortcutGuard_, &ShortcutGuard::unavailable, this, [this](QAction* action) {
        const QString name = action->text().remove(QLatin1Char('&'));
        const QString why = action->property(RunControls::unavailableProperty()).toString();
        showStatus(why.isEmpty()
                       ? tr("%1 (%2) is not available now").arg(name, action->shortcut().toString())
                       : tr("%1 (%2) is not available now: %3").arg(name, action->shortcut().toString(), why));
    });
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    // The platform's redo (Ctrl+Shift+Z, and Ctrl+Y where that is usual) and Ctrl+Shift+Z everywhere.
    QList<QKeySequence> redoKeys = standardKeys(QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y))) redoKeys.append(QKeySequence(Qt::CTRL | Qt::Key_Y));
    redo->setShortcuts(redoKeys);
    edit->addAction(undo);
    edit->addAction(redo);
    addActions({undo, redo});
}

void MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    showQAction_ = view->addAction(tr("Show &Q values"));
    showQAction_->setCheckable(true);
    showQAction_->setShortcut(Qt::Key_Q);
    showQAction_->setShortcutContext(Qt::WindowShortcut);
    showQAction_->setToolTip(
        tr("Four wedges per cell with the learned Q(s,a), for algorithms that learn Q "
           "(Q-learning, SARSA)"));
    showQAction_->setProperty(RunControls::unavailableProperty(),
                              tr("this algorithm learns V, not Q (choose Q-learning or SARSA)"));
    showQAction_->setEnabled(false);
    addAction(showQAction_);
    connect(showQAction_, &QAction::toggled, valueTable_, &ValueTableView::setShowQ);
    connect(valueTable_, &ValueTableView::showQChanged, showQAction_, &QAction::setChecked);
    view->addSeparator();
    for (QDockWidget* dock : docks()) {
        view->addAction(dock->toggleViewAction());
        // A dock tabbed behind another comes to the front when chosen: the teacher sees what was asked for.
        connect(dock->toggleViewAction(), &QAction::triggered, dock, [dock](bool shown) {
            if (shown) dock->raise();
        });
    }
    curvesDock_->toggleViewAction()->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    addAction(curvesDock_->toggleViewAction());
    QAction* fullScreen = view->addAction(tr("&Full screen"));
    fullScreen->setCheckable(true);
    fullScreen->setShortcuts(standardKeys(QKeySequence::FullScreen, QKeySequence(Qt::Key_F11)));
    addAction(fullScreen);
    connect(fullScreen, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });
    QAction* reset = view->addAction(tr("&Reset layout"));
    reset->setObjectName(QStringLiteral("resetLayoutAction"));
    reset->setToolTip(tr("The docks and the window as at the first start"));
    connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
    view->addSeparator();
    view->addMenu(createLanguageMenu(view, [this](const QString& when) { showStatus(when); }));
}

void MainWindow::resetRun() {
    if (refusedWhileStuck()) return;
    SessionChoice choice = session_.choice();
    choice.seed = static_cast<uint32_t>(setupPanel_->seedBox()->value());
    // A run of many steps (a minute at full speed) is asked about first, as another world is: a hurried R among
    // other keys cost a run of millions. A short one (a few iterations shown one by one) starts over at once.
    const long long steps = session_.runner().snapshot().steps + session_.earlierSteps();
    if (steps >= kAskBeforeResetSteps) {
        QMessageBox box(
            QMessageBox::Question, tr("Reset"),
            tr("Start over with seed %1? The %L2 steps learned so far are discarded.").arg(choice.seed).arg(steps),
            QMessageBox::NoButton, this);
        box.setObjectName(QStringLiteral("resetRunPrompt"));
        QPushButton* startOver = box.addButton(tr("&Start over"), QMessageBox::AcceptRole);
        box.addButton(tr("&Keep learning"), QMessageBox::RejectRole);
        box.setDefaultButton(startOver);
        box.exec();
        if (box.clickedButton() != startOver) return;
    }
    if (startWith(choice)) statusBar()->showMessage(tr("Reset with seed %1: learning starts over").arg(choice.seed));
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's docks: the reward and world editor, whose edits go to the
// running world, and the robot view; and the title that shows unsaved edits.
#include <QDockWidget>
#include <QScrollArea>
#include <QStatusBar>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/robot_view.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/main_window.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_files.h"

namespace crawlerlab::gui {

void MainWindow::buildDocks() {
    document_ = new WorldDocument(this);
    editorPanel_ = new WorldEditorPanel(*document_, this);
    editorDock_ = new QDockWidget(tr("Reward and world editor"), this);
    editorDock_->setObjectName(QStringLiteral("editorDock"));
    // Set, not hinted: the brushes' tool bar would otherwise widen the window past 1280 pixels.
    editorPanel_->setMinimumWidth(300);
    editorDock_->setWidget(editorPanel_);
    addDockWidget(Qt::RightDockWidgetArea, editorDock_);
    robotView_ = new RobotView(this);
    robotView_->setMinimumSize(240, 160);
    robotDock_ = new QDockWidget(tr("Robot"), this);
    robotDock_->setObjectName(QStringLiteral("robotDock"));
    robotDock_->setWidget(robotView_);
    addDockWidget(Qt::RightDockWidgetArea, robotDock_);
    resizeDocks({editorDock_, robotDock_}, {520, 240}, Qt::Vertical);
    // Monitor mode: the robot learns on board, the panel shows its V and R in the value table.
    robotPanel_ = new RobotPanel(this);
    robotPanel_->setValueTable(valueTable_);
    robotPanel_->setWorldSource([this] { return session_.model(); });
    robotPanel_->setValueSource([this] {
        const std::vector<core::Value> v = session_.runner().snapshot().agent.values;
        return std::vector<double>(v.begin(), v.end());
    });
    robotLinkDock_ = new QDockWidget(tr("Robot link"), this);
    robotLinkDock_->setObjectName(QStringLiteral("robotLinkDock"));
    // The panel scrolls: with the lab robot's servos it is taller than a 768-pixel screen leaves the dock.
    auto* robotLinkScroll = new QScrollArea(robotLinkDock_);
    robotLinkScroll->setWidget(robotPanel_);
    robotLinkScroll->setWidgetResizable(true);
    robotLinkScroll->setFrameShape(QFrame::NoFrame);
    robotLinkDock_->setWidget(robotLinkScroll);
    addDockWidget(Qt::RightDockWidgetArea, robotLinkDock_);
    tabifyDockWidget(robotDock_, robotLinkDock_);
    robotLinkDock_->hide();
    connect(robotPanel_, &RobotPanel::message, this, &MainWindow::showStatus);
    resizeDocks({editorDock_}, {470}, Qt::Horizontal);
    connect(document_, &WorldDocument::edited, this, &MainWindow::onWorldEdited);
    connect(document_, &WorldDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(editorPanel_, &WorldEditorPanel::errorOccurred, this, &MainWindow::showError);
}

QString MainWindow::worldKey() const {
    return session_.choice().environmentId == QLatin1String("crawler-table") ? QStringLiteral("table")
                                                                             : QStringLiteral("world");
}

void MainWindow::syncDocument() {
    const SessionChoice& choice = session_.choice();
    const World* model = session_.model();
    // An edited world is the document's own (an algorithm changed under it, a structural edit): kept as it is.
    if (choice.world && model && *model == document_->world()) {
        updateTitle();
        return;
    }
    const QString source = choice.environmentParameters.value(worldKey()).toString();
    document_->load(model ? *model : World(), isWorldFileSource(source) ? source : QString());
    if (choice.world) document_->edit(*choice.world, tr("Session world"));
    const bool editable = session_.isWorldEditable();
    editorPanel_->setEditable(
        editable, editable ? QString()
                           : tr("This environment computes its rewards itself (shown here read-only). "
                                "Save it as a world file and open that to edit it."));
    updateTitle();
}

void MainWindow::onWorldEdited(const World& world, bool structural) {
    const bool wasRunning = session_.runner().isRunning();
    const bool wasFullSpeed = runCommands_->isFullSpeed();
    bool restarted = false;
    QString error;
    if (!session_.applyWorldEdit(world, structural, &restarted, &error)) {
        showError(error);
        return;
    }
    if (restarted) {
        showChoice();
        refreshNow();
        // The run goes on as it was, on the changed world.
        if (wasRunning) wasFullSpeed ? runCommands_->runFullSpeed() : runCommands_->runTimed();
        statusBar()->showMessage(tr("World changed: learning starts over on the edited world"));
    } else {
        statusBar()->showMessage(tr("Reward changed: applies from the next step; what was learned stays"));
    }
    updateTitle();
}

void MainWindow::updateTitle() {
    const QString path = document_->path();
    const QString name = !path.isEmpty() ? path.section(QLatin1Char('/'), -1)
                                         : !document_->world().name.isEmpty() ? document_->world().name
                                                                              : tr("untitled world");
    setWindowTitle(tr("%1[*] — CrawlerLab").arg(name));
    setWindowModified(document_->isModified());
}

bool MainWindow::chooseCrawler(const QString& surface) {
    if (!worldFiles_->maybeKeepEdits()) return false;
    SessionChoice choice = session_.choice();
    choice.environmentId = QStringLiteral("crawler");
    choice.environmentParameters = {{QStringLiteral("surface"), surface}};
    choice.world.reset();
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("The kinematic crawler on %1: watch it in the Robot view").arg(surface));
    return true;
}

}  // namespace crawlerlab::gui

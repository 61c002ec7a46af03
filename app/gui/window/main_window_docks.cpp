// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The window's docks: the reward and world editor, whose edits go to the running world, the robot view and the
// robot link; where they go at the first start and after View → Reset layout; and the title that shows the world
// that learns, with its unsaved edits.
#include <QDockWidget>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QShowEvent>
#include <QStatusBar>
#include <QTimer>
#include <QWindow>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/robot_view.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/screen_fit.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/table_source_note.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/window_settings.h"
#include "app/gui/world/preset_names.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_editor_panel.h"
#include "app/gui/world/world_files.h"

namespace crawlerlab::gui {

namespace {
// A dock's content in a scroll area: a low window scrolls the dock rather than growing past the screen.
// A frame of a title bar and borders, as desktops draw them around a window.
const QSize kUsualFrame(8, 40);
// Long enough to read a failure twice; the robot panel keeps showing it after.
const int kRobotMessageMs = 10000;

QScrollArea* scrolled(QWidget* content, QWidget* parent) {
    auto* area = new QScrollArea(parent);
    area->setWidget(content);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // As wide as the content needs, so that nothing in it is cut; as low as a few rows of it.
    area->setMinimumWidth(content->minimumSizeHint().width() + area->verticalScrollBar()->sizeHint().width());
    return area;
}

QDockWidget* makeDock(const QString& title, const QString& name, QWidget* content, QMainWindow* window) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(name);
    dock->setWidget(content);
    return dock;
}
}  // namespace

void MainWindow::buildDocks() {
    document_ = new WorldDocument(this);
    editorPanel_ = new WorldEditorPanel(*document_, this);
    editorDock_ =
        makeDock(tr("Reward and world editor"), QStringLiteral("editorDock"), scrolled(editorPanel_, this), this);
    connect(document_, &WorldDocument::edited, this, &MainWindow::onWorldEdited);
    connect(document_, &WorldDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(editorPanel_, &WorldEditorPanel::errorOccurred, this, &MainWindow::showError);
}

void MainWindow::buildRobotDocks() {
    robotView_ = new RobotView(this);
    robotDock_ = makeDock(tr("Robot"), QStringLiteral("robotDock"), robotView_, this);
    // Monitor mode: the robot learns on board, the panel shows its V and R in the value table.
    robotPanel_ = new RobotPanel(this);
    robotPanel_->setValueTable(valueTable_);
    robotPanel_->setWorldSource([this] { return session_.model(); });
    robotPanel_->setValueSource([this] {
        const std::vector<core::Value> v = session_.runner().snapshot().agent.values;
        return std::vector<double>(v.begin(), v.end());
    });
    // The panel scrolls: with the lab robot's servos it is taller than a 768-pixel screen leaves the dock.
    // The paths typed into the port box are offered again at the next start.
    robotPanel_->setTypedPorts(rememberedPorts());
    connect(robotPanel_, &RobotPanel::typedPortsChanged, this,
            [](const QStringList& ports) { setRememberedPorts(ports); });
    robotLinkDock_ = makeDock(tr("Robot link"), QStringLiteral("robotLinkDock"), scrolled(robotPanel_, this), this);
    // The setup panel says so while the table is the robot's, and takes the run's tables back.
    connect(robotPanel_, &RobotPanel::showingRobotTablesChanged, this, [this](bool showing) {
        setupPanel_->tableSourceNote()->setSource(showing ? robotPanel_->tableSource() : QString());
        if (!showing) refreshNow();
    });
    connect(setupPanel_->tableSourceNote(), &TableSourceNote::backRequested, robotPanel_,
            &RobotPanel::stopShowingTables);
    // The robot's news is timed: the panel keeps it, and the status bar goes back to what the run is doing.
    connect(robotPanel_, &RobotPanel::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, kRobotMessageMs); });
}

void MainWindow::placeDocks() {
    // The right column reaches down to the bottom: the curves then sit under the table only, and the window's
    // height is the taller of the two columns, not their sum.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    addDockWidget(Qt::RightDockWidgetArea, editorDock_);
    addDockWidget(Qt::RightDockWidgetArea, robotDock_);
    addDockWidget(Qt::RightDockWidgetArea, robotLinkDock_);
    tabifyDockWidget(robotDock_, robotLinkDock_);
    robotDock_->raise();
    addDockWidget(Qt::BottomDockWidgetArea, curvesDock_);
    for (QDockWidget* dock : docks()) dock->setFloating(false);
    editorDock_->show();
    robotDock_->show();
    // Shown from View → Robot link and View → Learning curves: the table keeps its size on a projector.
    robotLinkDock_->hide();
    curvesDock_->hide();
    resizeDocks({editorDock_, robotDock_}, {420, 220}, Qt::Vertical);
}

QSize MainWindow::defaultSize() const {
    // A frame of a title bar and borders around it, as desktops draw them; a projector's 1024x768 is the least.
    const QSize frame = kUsualFrame;
    const QScreen* shown = screen() ? screen() : QGuiApplication::primaryScreen();
    const QSize available = shown ? shown->availableGeometry().size() - frame : QSize(1280, 800);
    // Never wider than the screen: before the window is first shown its minimum is that of one row of run
    // controls (they flow into two rows once laid out), more than a projector's 1024 in German.
    return QSize(std::min(1280, available.width()), std::min(800, available.height()))
        .expandedTo(minimumSizeHint())
        .boundedTo(available);
}

void MainWindow::fitToScreen() {
    raiseFloatingDocks();
    const QScreen* shown = screen() ? screen() : QGuiApplication::primaryScreen();
    if (!shown || isFullScreen() || isMaximized()) return;
    // The window manager's frame, once it has framed the window; a usual one until then.
    const QSize frame = (frameGeometry().size() - size()).expandedTo(kUsualFrame);
    const QSize room = shown->availableGeometry().size() - frame;
    if (width() <= room.width() && height() <= room.height()) return;
    resize(size().boundedTo(room));  // the layout keeps it at its minimum at least
}

void MainWindow::raiseFloatingDocks() {
    for (QDockWidget* dock : docks()) {
        if (!dock->isFloating() || !dock->isVisible()) continue;
        // Restored before the window was on the screen, a floating dock was mapped without it as its parent
        // window, and the window manager put the window over it; and its size is the one of the last screen
        // and language (German's is wider than a projector).
        if (dock->windowHandle() && windowHandle()) dock->windowHandle()->setTransientParent(windowHandle());
        fitOnScreen(dock);
        dock->raise();
    }
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (fitted_ || event->spontaneous()) return;
    fitted_ = true;
    // Once the layout has settled with the window on the screen.
    QTimer::singleShot(0, this, &MainWindow::fitToScreen);
}

void MainWindow::resetLayout() {
    restoreState(defaultLayout_);
    placeDocks();
    if (isFullScreen() || isMaximized()) showNormal();
    resize(defaultSize());
    forgetWindowLayout();
    showStatus(tr("The layout is as at the first start"));
}

void MainWindow::restoreLayout() {
    const QByteArray geometry = savedGeometry(), layout = savedLayout();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) resize(defaultSize());
    if (!layout.isEmpty()) restoreState(layout);
}

QList<QDockWidget*> MainWindow::docks() const {
    return {editorDock_, robotDock_, robotLinkDock_, curvesDock_};
}

QString MainWindow::worldKey() const {
    const EnvironmentPlugin* plugin = session_.registry().environmentPlugin(session_.choice().environmentId);
    return plugin ? SetupPanel::worldKeyOf(plugin->parameters()) : QString();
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
    editorPanel_->setEditable(editable, editable
                                            ? QString()
                                            : tr("This environment computes its rewards itself (shown here read-only). "
                                                 "Save it as a world file and open that to edit it."));
    updateTitle();
}

void MainWindow::onWorldEdited(const World& world, bool structural) {
    // The world that learns is already the one the undo brings back.
    if (takingBackAnEdit_) return;
    // A new wall or terminal starts learning over, which waits for the plugin's call: while one is stuck that
    // would freeze the window. The edit is taken back (after the undo stack has it) and the note says why.
    if (structural && refusedWhileStuck()) {
        QTimer::singleShot(0, this, [this] {
            takingBackAnEdit_ = true;
            document_->undoStack()->undo();
            takingBackAnEdit_ = false;
        });
        return;
    }
    // Learning, not merely busy: the previous edit may still be on its way to the agent, and that is no run.
    const bool wasRunning = session_.runner().isLearning();
    const bool wasFullSpeed = runCommands_->isFullSpeed();
    // Whether the rewards changed at all: a rename (or its undo) is an edit too, but of no reward.
    const World* before = session_.model();
    const bool rewardsChanged = !before || before->rewards != world.rewards || before->arrive != world.arrive;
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
    } else if (rewardsChanged) {
        statusBar()->showMessage(tr("Reward changed: applies from the next step; what was learned stays"));
    } else {
        statusBar()->showMessage(tr("World's name or description changed: what was learned stays"));
    }
    updateTitle();
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — CrawlerLab").arg(worldTitle()));
    setWindowModified(document_->isModified());
    // The World box says so too: what learns is no longer the preset or file of that name.
    setupPanel_->worldChooser()->setEdited(document_->isModified());
}

QString MainWindow::worldTitle() const {
    // The world that learns: its name (a saved copy keeps it), its file's name when it has no name of its own.
    const QString path = document_->path();
    // Without a world of its own (the robot in remote mode) what learns is the environment, named with its port.
    const SessionChoice& choice = session_.choice();
    const EnvironmentPlugin* environment = session_.registry().environmentPlugin(choice.environmentId);
    const QString port = choice.environmentParameters.value(QStringLiteral("port")).toString();
    const QString learner = !environment     ? QString()
                            : port.isEmpty() ? environment->name()
                                             : tr("%1 at %2").arg(environment->name(), port);
    const QString name = !document_->world().name.isEmpty()        ? presetNameInLanguage(document_->world().name)
                         : !path.isEmpty()                         ? path.section(QLatin1Char('/'), -1)
                         : !session_.model() && !learner.isEmpty() ? learner
                                                                   : tr("untitled world");
    const QString file = !path.isEmpty() && !document_->world().name.isEmpty()
                             ? QStringLiteral(" (%1)").arg(path.section(QLatin1Char('/'), -1))
                             : QString();
    return name + file;
}

bool MainWindow::chooseCrawler(const QString& surface) {
    if (!mayDiscardRun(surface) || !worldFiles_->maybeKeepEdits()) return false;
    SessionChoice choice = session_.choice();
    choice.environmentId = QStringLiteral("crawler");
    choice.environmentParameters = {{QStringLiteral("surface"), surface}};
    if (EnvironmentPlugin* plugin = session_.registry().environmentPlugin(choice.environmentId))
        for (auto [key, value] : classroomEnvironmentDefaults(*plugin).asKeyValueRange())
            if (!choice.environmentParameters.contains(key)) choice.environmentParameters[key] = value;
    choice.world.reset();
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("The kinematic crawler on %1: watch it in the Robot view").arg(surface));
    return true;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/main_window.h"

#include <QAction>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include "app/gui/robot/robot_panel.h"
#include "app/gui/robot/robot_view.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/script_chooser.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/window/keys_back_to_the_run.h"
#include "app/gui/window/shortcut_guard.h"
#include "app/gui/window/wheel_guard.h"
#include "app/gui/world/world_chooser.h"
#include "app/gui/world/world_files.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

namespace {
// 25 ms (40 frames/s) rather than 33: on a busy machine frames land late, and the table should still redraw
// at least 30 times a second. A frame of the 5x5 table costs about a millisecond.
const int kFrameIntervalMs = 25;
const QString kWorldKey = QStringLiteral("world");
const QString kTableKey = QStringLiteral("table");
const QString kGridWorld = QStringLiteral("gridworld");
const QString kCrawlerTable = QStringLiteral("crawler-table");
const QString kSerialCrawler = QStringLiteral("serial-crawler");

// The paper's two reward tables (Figures 9 and 10) are the reward-table crawler's; every other world is a grid world.
bool isCrawlerTable(const QString& source) {
    return source == QLatin1String("preset:flat") || source == QLatin1String("preset:rough") ||
           source == QLatin1String("flat") || source == QLatin1String("rough");
}

// The value table's least height while the banner is above it: five rows of cells that can still be read.
constexpr int kLeastTableHeightUnderABanner = 200;
}  // namespace

MainWindow::MainWindow(LearningSession& session, QWidget* parent) : QMainWindow(parent), session_(session) {
    setWindowTitle(tr("CrawlerLab"));
    errorBanner_ = new ErrorBanner(this);
    valueTable_ = new ValueTableView(this);
    runControls_ = new RunControls(this);
    runCommands_ = new RunCommands(session_.runner(), *runControls_, this);
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->addWidget(errorBanner_);
    centreLayout->addWidget(valueTable_, 1);
    centreLayout->addWidget(runControls_);
    // The banner's lines come out of the table's least height, not out of the screen: with the learning curves
    // open under a German window the column is already a projector high (the window grew 48 pixels past it, and
    // stayed so after the banner went).
    connect(errorBanner_, &ErrorBanner::shownChanged, this, [this, centreLayout](bool shown) {
        const int least = valueTable_->minimumSizeHint().height() - errorBanner_->minimumSizeHint().height() -
                          centreLayout->spacing();
        valueTable_->setMinimumHeight(shown ? qMax(kLeastTableHeightUnderABanner, least) : 0);
    });
    auto* splitter = new QSplitter(this);
    splitter->setObjectName(QStringLiteral("setupSplitter"));
    setupPanel_ = new SetupPanel(session_.registry(), this);
    splitter->addWidget(setupPanel_);
    splitter->addWidget(centre);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    // Neither side may be squeezed to nothing: the panel scrolls, the table shrinks to its minimum.
    splitter->setChildrenCollapsible(false);
    setCentralWidget(splitter);
    new WheelGuard(this);
    auto* keysBack = new KeysBackToTheRun(*this, *valueTable_);
    for (QAction* command : {runControls_->nextAction(), runControls_->runAction(), runControls_->fullSpeedAction(),
                             runControls_->pauseAction(), runControls_->resetAction()})
        keysBack->giveBackAfter(*command);
    buildDocks();
    buildRobotDocks();
    buildCurvesDock();
    placeDocks();
    defaultLayout_ = saveState();
    buildControllers();
    buildMenus();
    setAcceptDrops(true);

    connect(setupPanel_, &SetupPanel::environmentChosen, this, &MainWindow::chooseEnvironment);
    connect(setupPanel_, &SetupPanel::algorithmChosen, this, &MainWindow::chooseAlgorithm);
    connect(setupPanel_, &SetupPanel::scriptChosen, this, &MainWindow::chooseScript);
    connect(setupPanel_, &SetupPanel::scriptReloadRequested, this, &MainWindow::reloadScript);
    connect(setupPanel_, &SetupPanel::worldRequested, this, &MainWindow::openWorld);
    connect(setupPanel_, &SetupPanel::agentParameterChanged, this, &MainWindow::onAgentParameterChanged);
    connect(setupPanel_->agentEditor(), &ParameterEditor::inputRefused, this, &MainWindow::showStatus);
    connect(setupPanel_->environmentEditor(), &ParameterEditor::inputRefused, this, &MainWindow::showStatus);
    connect(setupPanel_, &SetupPanel::environmentParametersChanged, this, &MainWindow::onEnvironmentParameterChanged);
    connect(&session_, &LearningSession::failed, this, &MainWindow::onRunFailed);
    connect(runCommands_, &RunCommands::statusMessage, this, &MainWindow::showStatus);
    // The run's keys act on the run, even when the robot's tables are shown: those give way to the run's.
    for (QAction* action : runControls_->actions())
        connect(action, &QAction::triggered, robotPanel_, &RobotPanel::stopShowingTables);
    frameTimer_.setTimerType(Qt::PreciseTimer);
    frameTimer_.setInterval(kFrameIntervalMs);
    connect(&frameTimer_, &QTimer::timeout, this, &MainWindow::onFrame);
    frameTimer_.start();
    statusBar()->showMessage(tr("Choose a world and an algorithm"));
}

MainWindow::~MainWindow() {
    frameTimer_.stop();
    session_.runner().pause();
}

bool MainWindow::startWith(const SessionChoice& choice) {
    // A new run waits for the runner, which a call that stands still holds until its time limit: the window
    // would freeze and then start over behind the user's back, under the banner of the call's failure.
    if (refusedWhileStuck()) return false;
    runCommands_->forgetFullSpeed();
    // The robot remote mode drove, given back to the robot panel when the new run is not remote mode.
    const QString remotePort = session_.choice().environmentId == kSerialCrawler
                                   ? session_.choice().environmentParameters.value(QStringLiteral("port")).toString()
                                   : QString();
    QString error;
    if (!session_.start(choice, &error)) {
        showError(error);
        // The panel shows what runs, not what was asked for.
        showChoice();
        return false;
    }
    robotPanel_->stopShowingTables();
    if (!remotePort.isEmpty() && choice.environmentId != kSerialCrawler) robotPanel_->takeBack(remotePort);
    const QString key =
        SetupPanel::worldKeyOf(session_.registry().environmentPlugin(choice.environmentId)
                                   ? session_.registry().environmentPlugin(choice.environmentId)->parameters()
                                   : ParameterDescriptions());
    if (!key.isEmpty() && choice.environmentParameters.contains(key))
        lastWorld_[choice.environmentId] = choice.environmentParameters.value(key).toString();
    errorBanner_->dismiss();
    runCommands_->stuckCall().setNames(choice.agentId, choice.environmentId,
                                       choice.agentParameters.value(QStringLiteral("time_limit")).toDouble());
    curves_->clear();
    // A crawler's reward is its encoder's count of the distance (the robot in remote mode has no animation).
    curves_->setDistanceInCounts(session_.animation() != nullptr || choice.environmentId == kSerialCrawler);
    syncDocument();
    showChoice();
    refreshNow();
    return true;
}

bool MainWindow::startDefault(const QString& world, const QString& algorithmId) {
    // The paper's own simulation: the reward-table crawler on the flat surface, drawn in the robot view.
    SessionChoice choice;
    choice.environmentId = kCrawlerTable;
    choice.environmentParameters[kTableKey] = QStringLiteral("preset:flat");
    if (AgentPlugin* plugin = session_.registry().agentPlugin(choice.agentId))
        choice.agentParameters = classroomAgentDefaults(*plugin);
    choice.seed = static_cast<uint32_t>(setupPanel_->seedBox()->value());
    // The classroom demo first, so a bad --world or --algorithm still leaves a working window.
    const bool started = startWith(choice);
    if (started)
        statusBar()->showMessage(
            tr("Ready: the simulated crawler on the flat surface with value iteration, "
               "γ = 0.95 (its optimal 10-step gait needs 0.95). Press Run (Space)."));
    bool ok = started;
    // A bad --world and a bad --algorithm are both named: each step's error would replace the one before.
    QStringList errors;
    const auto noted = [&](bool stepOk) {
        const QString message = errorBanner_->message();
        if (!stepOk && !message.isEmpty() && !errors.contains(message)) errors.append(message);
        return stepOk;
    };
    // `crawlerlab --algorithm my_agent.py`: the script plugin that runs such a file, with this file (a missing
    // one is the plugin's to name, "cannot read it: No such file or directory", as when a session names it).
    const QString runner = session_.registry().scriptAgentPluginFor(algorithmId);
    if (!runner.isEmpty()) {
        SessionChoice script = session_.choice();
        script.agentId = runner;
        script.agentParameters = classroomAgentDefaults(*session_.registry().agentPlugin(runner));
        script.agentParameters[QLatin1String(scriptFileKey())] = QFileInfo(algorithmId).absoluteFilePath();
        ok = noted(startWith(script)) && ok;
        // The ready message above names value iteration; this one the agent that runs.
        if (ok) statusBar()->showMessage(tr("Python agent %1: learning starts").arg(QFileInfo(algorithmId).fileName()));
    } else if (algorithmId != choice.agentId) {
        ok = noted(chooseAlgorithm(algorithmId)) && ok;
    }
    static const QStringList kKinematicSurfaces = {"carpet", "table", "snow", "cs188"};
    if (world.startsWith(QLatin1String("crawler:")) && kKinematicSurfaces.contains(world.mid(8)))
        ok = noted(chooseCrawler(world.mid(8))) && ok;
    else if (world != choice.environmentParameters.value(kTableKey).toString())
        ok = noted(openWorld(world)) && ok;
    if (errors.size() > 1) showError(errors.join(QLatin1Char('\n')));
    return ok;
}

bool MainWindow::openWorld(const QString& source) {
    if (!mayDiscardRun(source) || !worldFiles_->maybeKeepEdits()) {
        showChoice();
        return false;
    }
    SessionChoice choice = session_.choice();
    // flat and rough are the reward-table crawler's; a file stays with a world-taking kind, else the grid world.
    const bool worldKind = choice.environmentId == kGridWorld || choice.environmentId == kCrawlerTable;
    const bool presetOnly = source.startsWith(QLatin1String("preset:"));
    QString kind = worldKind ? choice.environmentId : kGridWorld;
    if (isCrawlerTable(source))
        kind = kCrawlerTable;
    else if (presetOnly)
        kind = kGridWorld;
    if (kind != choice.environmentId) choice.environmentParameters.clear();
    choice.environmentId = kind;
    choice.environmentParameters[kind == kGridWorld ? kWorldKey : kTableKey] = source;
    choice.world.reset();
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("World %1 loaded: learning starts over").arg(source));
    return true;
}

bool MainWindow::mayDiscardRun(const QString& what) {
    // A run, not an edit or a parameter on its way to the agent (those keep the runner busy for a moment too).
    if (!session_.runner().isLearning()) return true;
    QMessageBox box(QMessageBox::Question, tr("Learning is running"),
                    tr("Learning is running. Start over with %1? What was learned so far is discarded.").arg(what),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("discardRunPrompt"));
    QPushButton* startOver = box.addButton(tr("&Start over"), QMessageBox::AcceptRole);
    box.addButton(tr("&Keep learning"), QMessageBox::RejectRole);
    box.setDefaultButton(startOver);
    box.exec();
    return box.clickedButton() == startOver;
}

bool MainWindow::chooseAlgorithm(const QString& agentId) {
    AgentPlugin* plugin = session_.registry().agentPlugin(agentId);
    if (!plugin) {
        showError(tr("Unknown algorithm \"%1\" (loaded: %2)")
                      .arg(agentId, session_.registry().agentIds().join(QStringLiteral(", "))));
        showChoice();
        return false;
    }
    if (session_.isStarted() && agentId == session_.choice().agentId) return true;  // as a kind chosen again
    if (!mayDiscardRun(plugin->name())) {
        showChoice();
        return false;
    }
    SessionChoice choice = session_.choice();
    choice.agentId = agentId;
    choice.agentParameters = classroomAgentDefaults(*plugin);
    if (!session_.model()) {
        // On the robot: one that cannot learn there is refused before the robot's run is touched.
        EnvironmentPlugin* environment = session_.registry().environmentPlugin(choice.environmentId);
        const QString refusal =
            session_.whyNotWithoutModel(choice, environment ? environment->name() : choice.environmentId);
        if (!refusal.isEmpty()) {
            showError(refusal);
            showChoice();
            return false;
        }
    }
    if (session_.registry().scriptAgentPlugin(agentId)) {
        // Without its file such an algorithm cannot start: the file comes first.
        const QString file = ScriptChooser::askForFile(this, QString());
        if (file.isEmpty()) {
            showChoice();
            return false;
        }
        choice.agentParameters[QLatin1String(scriptFileKey())] = file;
    }
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("Algorithm: %1").arg(plugin->name()));
    return true;
}

bool MainWindow::chooseEnvironment(const QString& environmentId) {
    // The kind that learns, chosen again in its box (a combo box reports the same item too): nothing to change,
    // nothing to ask.
    if (session_.isStarted() && environmentId == session_.choice().environmentId) return true;
    EnvironmentPlugin* plugin = session_.registry().environmentPlugin(environmentId);
    if (!mayDiscardRun(plugin ? plugin->name() : environmentId) || !worldFiles_->maybeKeepEdits()) {
        showChoice();
        return false;
    }
    SessionChoice choice = session_.choice();
    choice.environmentId = environmentId;
    choice.environmentParameters = plugin ? classroomEnvironmentDefaults(*plugin) : ParameterSet();
    choice.world.reset();
    // A kind chosen again learns on the world it had: the box, the title and the editor show that one.
    const QString key = plugin ? SetupPanel::worldKeyOf(plugin->parameters()) : QString();
    if (!key.isEmpty() && lastWorld_.contains(environmentId))
        choice.environmentParameters[key] = lastWorld_[environmentId];
    if (environmentId == kSerialCrawler) {
        // An algorithm that plans with a model cannot drive a robot: said before the robot is let go of.
        const QString refusal = session_.whyNotWithoutModel(choice, plugin ? plugin->name() : environmentId);
        if (!refusal.isEmpty()) {
            showError(refusal);
            showChoice();
            return false;
        }
        // Remote mode drives the robot the robot panel talks to: the panel lets go of the port first.
        const QString port = robotPanel_->handOver();
        if (port.isEmpty()) {
            showError(tr("Remote mode needs the robot: connect to it in View → Robot link, or start the virtual "
                         "robot there, then choose %1 again")
                          .arg(plugin ? plugin->name() : environmentId));
            robotLinkDock_->show();
            robotLinkDock_->raise();
            showChoice();
            return false;
        }
        choice.environmentParameters[QStringLiteral("port")] = port;
        // A remote run that cannot start gives the robot straight back, or the panel would wait for it.
        if (!startWith(choice)) {
            if (session_.choice().environmentId != kSerialCrawler) robotPanel_->takeBack(port);
            return false;
        }
    } else if (!startWith(choice)) {
        return false;
    }
    if (environmentId == kSerialCrawler)
        statusBar()->showMessage(tr("Remote mode: %1 learns on the robot at %2, one move per step")
                                     .arg(session_.registry().agentPlugin(choice.agentId)->name(),
                                          choice.environmentParameters.value(QStringLiteral("port")).toString()));
    return true;
}

void MainWindow::showChoice() {
    setupPanel_->showChoice(session_.choice(), session_.agentDescriptions());
    shownSteps_ = -1;
}

namespace {
// "Discount γ = 0,5" as the setup panel names the parameter and in the language's numbers, not "gamma = 0.5".
QString shownSetting(const ParameterDescriptions& descriptions, const QString& key, const QVariant& value) {
    QString label = key;
    for (const ParameterDescription& d : descriptions)
        if (d.key == key && !d.label.isEmpty()) label = d.label;
    const bool number = value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Float;
    return QStringLiteral("%1 = %2").arg(label,
                                         number ? QLocale().toString(value.toDouble(), 'g', 6) : value.toString());
}
}  // namespace

void MainWindow::onAgentParameterChanged(const QString& key, const QVariant& value) {
    // Numbers and flags (γ, ε, α) are changed between two steps of the running agent. A choice (mode,
    // variant, sweep) or a text changes what the agent is built of, so it starts learning over instead.
    if (restartsLearning(key)) {
        SessionChoice choice = session_.choice();
        choice.agentParameters = setupPanel_->agentEditor()->values();
        if (startWith(choice))
            statusBar()->showMessage(
                tr("%1: learning starts over").arg(shownSetting(session_.agentDescriptions(), key, value)));
        return;
    }
    QString error;
    if (!session_.applyAgentParameters(setupPanel_->agentEditor()->values(), &error)) {
        showError(error);
        return;
    }
    statusBar()->showMessage(
        tr("%1: applies from the next step").arg(shownSetting(session_.agentDescriptions(), key, value)));
}

bool MainWindow::restartsLearning(const QString& agentKey) const {
    for (const ParameterDescription& d : session_.agentDescriptions())
        if (d.key == agentKey) return d.type == ParameterType::Choice || d.type == ParameterType::Text;
    return true;
}

void MainWindow::onEnvironmentParameterChanged() {
    SessionChoice choice = session_.choice();
    choice.environmentParameters = setupPanel_->environmentEditor()->values();
    // The world is the World box's: kept as it runs, and only for a kind that has one.
    const QString key = worldKey();
    if (!key.isEmpty() && session_.choice().environmentParameters.contains(key))
        choice.environmentParameters[key] = session_.choice().environmentParameters.value(key);
    if (startWith(choice)) statusBar()->showMessage(tr("Environment changed: learning starts over"));
}

void MainWindow::showError(const QString& message) {
    errorBanner_->showError(message);
    // The status bar has one line: the summary; a traceback below it is the banner's.
    statusBar()->showMessage(message.section(QLatin1Char('\n'), 0, 0));
}

void MainWindow::showStatus(const QString& message) {
    statusBar()->showMessage(message);
}

void MainWindow::onRunFailed(const QString& message) {
    runCommands_->forgetFullSpeed();
    showError(tr("The run stopped: %1").arg(message));
    refreshNow();
}

void MainWindow::refreshNow() {
    shownSteps_ = -1;
    onFrame();
}

void MainWindow::onFrame() {
    if (!session_.isStarted()) return;
    const RunSnapshot snapshot = session_.runner().snapshot();
    const bool running = session_.runner().isRunning();
    // The controls show a run that goes on until Pause; Next stays usable while its own steps are computed.
    const bool learning = session_.runner().runsUntilPaused();
    // While running every frame is drawn (30 or more a second, so a run looks smooth); when idle only a changed one.
    if (running || snapshot.steps != shownSteps_ || learning != runControls_->showsRunning()) {
        // The robot's downloaded tables stay until the run is used again (robot_panel.h).
        if (!robotPanel_->showsRobotTables())
            valueTable_->showSnapshot(snapshot, session_.model(), session_.rows(), session_.cols());
        runControls_->showCounters(snapshot.steps + session_.earlierSteps(),
                                   snapshot.episodes + session_.earlierEpisodes());
        robotView_->setEarlierSteps(session_.earlierSteps());
        robotView_->showSnapshot(session_.animation(), snapshot, session_.cols());
        showQAction_->setEnabled(valueTable_->hasQ());
        shownSteps_ = snapshot.steps;
    }
    // The curves take every new metric row; they redraw a few times a second, and at once when the run stops.
    curves_->setEarlierCounts(session_.earlierSteps(), session_.earlierEpisodes());
    curves_->pull(session_.runner(), snapshot.steps, snapshot.episodes, !running);
    // The robot's move is interpolated over the frames after its step arrived.
    if (robotView_->isMoving()) robotView_->update();
    if (learning != runControls_->showsRunning()) runControls_->setRunning(learning, runCommands_->isFullSpeed());
    showStuckCall(snapshot);
}

void MainWindow::showStuckCall(const RunSnapshot& snapshot) {
    StuckCallWatch& stuck = runCommands_->stuckCall();
    const bool pauseWaited = stuck.isStuck() && stuck.pauseWaits();
    stuck.look();
    if (!stuck.isStuck()) {
        // A call that returned after all (a slow one): its note goes, unless something was said since (a failure).
        if (!shownStuckNote_.isEmpty() && statusBar()->currentMessage() == shownStuckNote_) {
            if (pauseWaited)
                statusBar()->showMessage(tr("Paused"));
            else
                statusBar()->clearMessage();
        }
        shownStuckNote_.clear();
        return;
    }
    // The steps done before the call, which no snapshot has brought (the runner cannot publish from inside it).
    // The call's step counts the reopened session's steps too (the Stepper's messages do); the snapshot does not.
    if (stuck.stepsDone() - session_.earlierSteps() > snapshot.steps)
        runControls_->showCounters(stuck.stepsDone(), snapshot.episodes + session_.earlierEpisodes());
    const QString note = stuck.note();
    if (note != shownStuckNote_) statusBar()->showMessage(note);
    shownStuckNote_ = note;
}

bool MainWindow::refusedWhileStuck() {
    StuckCallWatch& stuck = runCommands_->stuckCall();
    stuck.look();
    if (!stuck.isStuck()) return false;
    stuck.noteRefused();
    shownStuckNote_ = stuck.note();
    statusBar()->showMessage(shownStuckNote_);
    return true;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/main_window.h"

#include <QAction>
#include <QFileInfo>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include "app/gui/robot/robot_view.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/parameter_editor.h"
#include "app/gui/run/run_commands.h"
#include "app/gui/run/run_controls.h"
#include "app/gui/run/script_chooser.h"
#include "app/gui/run/setup_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/window/error_banner.h"
#include "app/gui/world/world_files.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

namespace {
// 25 ms (40 frames/s) rather than 33: on a busy machine frames land late, and the table should still redraw
// at least 30 times a second. A frame of the 5x5 table costs about a millisecond.
const int kFrameIntervalMs = 25;
const QString kWorldKey = QStringLiteral("world");

// `defaults`, with the values `kept` has for the same keys.
ParameterSet withValuesOf(ParameterSet defaults, const ParameterSet& kept) {
    for (auto it = defaults.begin(); it != defaults.end(); ++it)
        if (kept.contains(it.key())) it.value() = kept.value(it.key());
    return defaults;
}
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
    auto* splitter = new QSplitter(this);
    setupPanel_ = new SetupPanel(session_.registry(), this);
    splitter->addWidget(setupPanel_);
    splitter->addWidget(centre);
    splitter->setStretchFactor(1, 1);
    setCentralWidget(splitter);
    buildDocks();
    buildCurvesDock();
    buildControllers();
    buildMenus();

    connect(setupPanel_, &SetupPanel::environmentChosen, this, &MainWindow::chooseEnvironment);
    connect(setupPanel_, &SetupPanel::algorithmChosen, this, &MainWindow::chooseAlgorithm);
    connect(setupPanel_, &SetupPanel::scriptChosen, this, &MainWindow::chooseScript);
    connect(setupPanel_, &SetupPanel::scriptReloadRequested, this, &MainWindow::reloadScript);
    connect(setupPanel_, &SetupPanel::worldRequested, this, &MainWindow::openWorld);
    connect(setupPanel_, &SetupPanel::agentParameterChanged, this, &MainWindow::onAgentParameterChanged);
    connect(setupPanel_, &SetupPanel::environmentParametersChanged, this, &MainWindow::onEnvironmentParameterChanged);
    connect(&session_, &LearningSession::failed, this, &MainWindow::onRunFailed);
    connect(runCommands_, &RunCommands::statusMessage, this, &MainWindow::showStatus);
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
    runCommands_->forgetFullSpeed();
    QString error;
    if (!session_.start(choice, &error)) {
        showError(error);
        return false;
    }
    errorBanner_->dismiss();
    curves_->clear();
    syncDocument();
    showChoice();
    refreshNow();
    return true;
}

bool MainWindow::startDefault(const QString& world, const QString& algorithmId) {
    SessionChoice choice;
    choice.environmentParameters[kWorldKey] = QStringLiteral("preset:flat");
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
    // `crawlerlab --algorithm my_agent.py`: the script plugin that runs such a file, with this file.
    const QString runner = session_.registry().scriptAgentPluginFor(algorithmId);
    if (!runner.isEmpty() && QFileInfo(algorithmId).isFile()) {
        SessionChoice script = session_.choice();
        script.agentId = runner;
        script.agentParameters = classroomAgentDefaults(*session_.registry().agentPlugin(runner));
        script.agentParameters[QLatin1String(scriptFileKey())] = QFileInfo(algorithmId).absoluteFilePath();
        ok = startWith(script) && ok;
        // The ready message above names value iteration; this one the agent that runs.
        if (ok) statusBar()->showMessage(tr("Python agent %1: learning starts").arg(QFileInfo(algorithmId).fileName()));
    } else if (algorithmId != choice.agentId) {
        ok = chooseAlgorithm(algorithmId) && ok;
    }
    static const QStringList kKinematicSurfaces = {"carpet", "table", "snow", "cs188"};
    if (world.startsWith(QLatin1String("crawler:")) && kKinematicSurfaces.contains(world.mid(8)))
        ok = chooseCrawler(world.mid(8)) && ok;
    else if (world != choice.environmentParameters.value(kWorldKey).toString())
        ok = openWorld(world) && ok;
    return ok;
}

bool MainWindow::openWorld(const QString& source) {
    if (!worldFiles_->maybeKeepEdits()) return false;
    SessionChoice choice = session_.choice();
    // Into the grid world, the environment a world file is for (the reward-table crawler reads tables).
    if (choice.environmentId != QLatin1String("gridworld") && choice.environmentId != QLatin1String("crawler-table")) {
        choice.environmentId = QStringLiteral("gridworld");
        choice.environmentParameters.clear();
    }
    choice.environmentParameters[choice.environmentId == QLatin1String("gridworld") ? kWorldKey
                                                                                    : QStringLiteral("table")] = source;
    choice.world.reset();
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("World %1 loaded: learning starts over").arg(source));
    return true;
}

bool MainWindow::chooseAlgorithm(const QString& agentId) {
    AgentPlugin* plugin = session_.registry().agentPlugin(agentId);
    if (!plugin) {
        showError(tr("Unknown algorithm \"%1\" (loaded: %2)")
                      .arg(agentId, session_.registry().agentIds().join(QStringLiteral(", "))));
        showChoice();
        return false;
    }
    SessionChoice choice = session_.choice();
    choice.agentId = agentId;
    choice.agentParameters = classroomAgentDefaults(*plugin);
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

bool MainWindow::chooseScript(const QString& file) {
    SessionChoice choice = session_.choice();
    const QString fileKey = QLatin1String(scriptFileKey());
    // The script's own parameters start at its defaults; the plugin's (the time limit) stay as they were.
    choice.agentParameters =
        withValuesOf(classroomAgentDefaults(*session_.registry().agentPlugin(choice.agentId)), choice.agentParameters);
    choice.agentParameters[fileKey] = file;
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("Python agent %1: learning starts").arg(QFileInfo(file).fileName()));
    return true;
}

bool MainWindow::reloadScript() {
    SessionChoice choice = session_.choice();
    ScriptAgentPlugin* scripts = session_.registry().scriptAgentPlugin(choice.agentId);
    const QString file = choice.agentParameters.value(QLatin1String(scriptFileKey())).toString();
    if (!scripts || file.isEmpty()) return false;
    // The edited file may describe other parameters now: the values of those it still has are kept.
    QString error;
    const std::optional<ParameterDescriptions> described = scripts->scriptParameters(file, &error);
    if (!described) {
        showError(error);
        return false;
    }
    choice.agentParameters = withValuesOf(defaultParameters(*described), choice.agentParameters);
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("%1 reloaded: learning starts over").arg(QFileInfo(file).fileName()));
    return true;
}

bool MainWindow::chooseEnvironment(const QString& environmentId) {
    if (!worldFiles_->maybeKeepEdits()) {
        showChoice();
        return false;
    }
    SessionChoice choice = session_.choice();
    choice.environmentId = environmentId;
    choice.environmentParameters.clear();
    choice.world.reset();
    return startWith(choice);
}

void MainWindow::showChoice() {
    setupPanel_->showChoice(session_.choice(), session_.agentDescriptions());
    shownSteps_ = -1;
}

void MainWindow::onAgentParameterChanged(const QString& key, const QVariant& value) {
    // Numbers and flags (γ, ε, α) are changed between two steps of the running agent. A choice (mode,
    // variant, sweep) or a text changes what the agent is built of, so it starts learning over instead.
    if (restartsLearning(key)) {
        SessionChoice choice = session_.choice();
        choice.agentParameters = setupPanel_->agentEditor()->values();
        if (startWith(choice)) statusBar()->showMessage(tr("%1 = %2: learning starts over").arg(key, value.toString()));
        return;
    }
    QString error;
    if (!session_.applyAgentParameters(setupPanel_->agentEditor()->values(), &error)) {
        showError(error);
        return;
    }
    statusBar()->showMessage(tr("%1 = %2: applies from the next step").arg(key, value.toString()));
}

bool MainWindow::restartsLearning(const QString& agentKey) const {
    for (const ParameterDescription& d : session_.agentDescriptions())
        if (d.key == agentKey) return d.type == ParameterType::Choice || d.type == ParameterType::Text;
    return true;
}

void MainWindow::onEnvironmentParameterChanged() {
    SessionChoice choice = session_.choice();
    choice.environmentParameters = setupPanel_->environmentEditor()->values();
    choice.environmentParameters[kWorldKey] = session_.choice().environmentParameters.value(kWorldKey);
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
    // While running every frame is drawn (30 or more a second, so a run looks smooth); when idle only a changed one.
    if (running || snapshot.steps != shownSteps_ || running != runControls_->showsRunning()) {
        valueTable_->showSnapshot(snapshot, session_.model(), session_.rows(), session_.cols());
        runControls_->showCounters(snapshot.steps + session_.earlierSteps(),
                                   snapshot.episodes + session_.earlierEpisodes());
        robotView_->showSnapshot(session_.animation(), snapshot, session_.cols());
        showQAction_->setEnabled(valueTable_->hasQ());
        shownSteps_ = snapshot.steps;
    }
    // The curves take every new metric row; they redraw a few times a second, and at once when the run stops.
    curves_->pull(session_.runner(), snapshot.steps, snapshot.episodes, !running);
    // The robot's move is interpolated over the frames after its step arrived.
    if (robotView_->isMoving()) robotView_->update();
    if (running != runControls_->showsRunning()) runControls_->setRunning(running);
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/main_window.h"

#include <QAction>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>
#include <limits>

#include "app/gui/error_banner.h"
#include "app/gui/learning_curves_panel.h"
#include "app/gui/parameter_editor.h"
#include "app/gui/robot_view.h"
#include "app/gui/run_controls.h"
#include "app/gui/value_table_view.h"
#include "app/gui/world_chooser.h"
#include "app/gui/world_document.h"

namespace crawlerlab::gui {

namespace {
// 25 ms (40 frames/s) rather than 33: on a busy machine frames land late, and the table should still redraw
// at least 30 times a second. A frame of the 5x5 table costs about a millisecond.
const int kFrameIntervalMs = 25;
const QString kWorldKey = QStringLiteral("world");
}  // namespace

MainWindow::MainWindow(LearningSession& session, QWidget* parent) : QMainWindow(parent), session_(session) {
    setWindowTitle(tr("CrawlerLab"));
    errorBanner_ = new ErrorBanner(this);
    valueTable_ = new ValueTableView(this);
    runControls_ = new RunControls(this);
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->addWidget(errorBanner_);
    centreLayout->addWidget(valueTable_, 1);
    centreLayout->addWidget(runControls_);
    auto* splitter = new QSplitter(this);
    splitter->addWidget(buildSettingsPanel());
    splitter->addWidget(centre);
    splitter->setStretchFactor(1, 1);
    setCentralWidget(splitter);
    buildDocks();
    buildCurvesDock();
    buildMenus();

    connect(&session_, &LearningSession::failed, this, &MainWindow::onRunFailed);
    connect(runControls_, &RunControls::delayChanged, this, [this](int ms) {
        if (!fullSpeed_ && session_.runner().isRunning()) session_.runner().setDelay(ms);
    });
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

QWidget* MainWindow::buildSettingsPanel() {
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    auto* environmentGroup = new QGroupBox(tr("Environment"), panel);
    auto* environmentLayout = new QFormLayout(environmentGroup);
    environmentBox_ = new QComboBox(environmentGroup);
    for (const QString& id : session_.registry().environmentIds())
        environmentBox_->addItem(session_.registry().environmentPlugin(id)->name(), id);
    worldChooser_ = new WorldChooser(environmentGroup);
    environmentEditor_ = new ParameterEditor(environmentGroup);
    environmentLayout->addRow(tr("Kind"), environmentBox_);
    environmentLayout->addRow(tr("World"), worldChooser_);
    environmentLayout->addRow(environmentEditor_);

    auto* agentGroup = new QGroupBox(tr("Algorithm"), panel);
    auto* agentLayout = new QFormLayout(agentGroup);
    algorithmBox_ = new QComboBox(agentGroup);
    for (const QString& id : session_.registry().agentIds())
        algorithmBox_->addItem(session_.registry().agentPlugin(id)->name(), id);
    agentEditor_ = new ParameterEditor(agentGroup);
    seed_ = new QSpinBox(agentGroup);
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setValue(1);
    seed_->setToolTip(
        tr("Seed of the agent's and the world's random numbers; applies at the next Reset, "
           "and the same seed repeats the same run"));
    // Long plugin names must not squeeze the labels: the boxes may be narrower than their longest item.
    for (QComboBox* box : {environmentBox_, algorithmBox_}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(12);
    }
    agentLayout->addRow(tr("Algorithm"), algorithmBox_);
    agentLayout->addRow(agentEditor_);
    agentLayout->addRow(tr("Seed"), seed_);
    layout->addWidget(environmentGroup);
    layout->addWidget(agentGroup);
    layout->addStretch(1);
    panel->setMinimumWidth(340);
    panel->setMaximumWidth(420);

    connect(environmentBox_, &QComboBox::activated, this,
            [this](int index) { chooseEnvironment(environmentBox_->itemData(index).toString()); });
    connect(algorithmBox_, &QComboBox::activated, this,
            [this](int index) { chooseAlgorithm(algorithmBox_->itemData(index).toString()); });
    connect(worldChooser_, &WorldChooser::worldRequested, this, &MainWindow::openWorld);
    connect(agentEditor_, &ParameterEditor::valueChanged, this, &MainWindow::onAgentParameterChanged);
    connect(environmentEditor_, &ParameterEditor::valueChanged, this, &MainWindow::onEnvironmentParameterChanged);
    return panel;
}

bool MainWindow::startWith(const SessionChoice& choice) {
    fullSpeed_ = false;
    QString error;
    if (!session_.start(choice, &error)) {
        showError(error);
        return false;
    }
    errorBanner_->dismiss();
    // A run on a new world starts counting again; a reopened session sets its offsets after this.
    stepOffset_ = episodeOffset_ = 0;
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
    choice.seed = static_cast<uint32_t>(seed_->value());
    // The classroom demo first, so a bad --world or --algorithm still leaves a working window.
    const bool started = startWith(choice);
    if (started)
        statusBar()->showMessage(
            tr("Ready: the simulated crawler on the flat surface with value iteration, "
               "γ = 0.95 (its optimal 10-step gait needs 0.95). Press Run (Space)."));
    bool ok = started;
    if (algorithmId != choice.agentId) ok = chooseAlgorithm(algorithmId) && ok;
    static const QStringList kKinematicSurfaces = {"carpet", "table", "snow", "cs188"};
    if (world.startsWith(QLatin1String("crawler:")) && kKinematicSurfaces.contains(world.mid(8)))
        ok = chooseCrawler(world.mid(8)) && ok;
    else if (world != choice.environmentParameters.value(kWorldKey).toString())
        ok = openWorld(world) && ok;
    return ok;
}

bool MainWindow::openWorld(const QString& source) {
    if (!maybeKeepEdits()) return false;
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
    if (!startWith(choice)) return false;
    statusBar()->showMessage(tr("Algorithm: %1").arg(plugin->name()));
    return true;
}

bool MainWindow::chooseEnvironment(const QString& environmentId) {
    if (!maybeKeepEdits()) {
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
    const SessionChoice& choice = session_.choice();
    environmentBox_->setCurrentIndex(environmentBox_->findData(choice.environmentId));
    algorithmBox_->setCurrentIndex(algorithmBox_->findData(choice.agentId));
    QSignalBlocker quietEnvironment(environmentEditor_), quietAgent(agentEditor_);
    if (EnvironmentPlugin* plugin = session_.registry().environmentPlugin(choice.environmentId)) {
        const ParameterDescriptions descriptions = plugin->parameters();
        bool hasWorld = false;
        for (const ParameterDescription& d : descriptions) hasWorld = hasWorld || d.key == kWorldKey;
        worldChooser_->setEnabled(hasWorld);
        if (hasWorld) worldChooser_->setCurrentSource(choice.environmentParameters.value(kWorldKey).toString());
        environmentEditor_->setDescriptions(descriptions, choice.environmentParameters, {kWorldKey});
    }
    if (AgentPlugin* plugin = session_.registry().agentPlugin(choice.agentId)) {
        agentEditor_->setDescriptions(plugin->parameters(), choice.agentParameters);
        if (QWidget* gamma = agentEditor_->editorFor(QStringLiteral("gamma")))
            gamma->setToolTip(gamma->toolTip() + tr("\nThe window starts with γ = 0.95: on the flat surface the "
                                                    "paper's γ = 0.9 learns a slower 8-step gait (0.375 per step)."));
    }
    shownSteps_ = -1;
}

void MainWindow::onAgentParameterChanged(const QString& key, const QVariant& value) {
    // Numbers and flags (γ, ε, α) are changed between two steps of the running agent. A choice (mode,
    // variant, sweep) or a text changes what the agent is built of, so it starts learning over instead.
    if (restartsLearning(key)) {
        SessionChoice choice = session_.choice();
        choice.agentParameters = agentEditor_->values();
        if (startWith(choice)) statusBar()->showMessage(tr("%1 = %2: learning starts over").arg(key, value.toString()));
        return;
    }
    QString error;
    if (!session_.applyAgentParameters(agentEditor_->values(), &error)) {
        showError(error);
        return;
    }
    statusBar()->showMessage(tr("%1 = %2: applies from the next step").arg(key, value.toString()));
}

bool MainWindow::restartsLearning(const QString& agentKey) const {
    const AgentPlugin* plugin = session_.registry().agentPlugin(session_.choice().agentId);
    if (!plugin) return true;
    for (const ParameterDescription& d : plugin->parameters())
        if (d.key == agentKey) return d.type == ParameterType::Choice || d.type == ParameterType::Text;
    return true;
}

void MainWindow::onEnvironmentParameterChanged() {
    SessionChoice choice = session_.choice();
    choice.environmentParameters = environmentEditor_->values();
    choice.environmentParameters[kWorldKey] = session_.choice().environmentParameters.value(kWorldKey);
    if (startWith(choice)) statusBar()->showMessage(tr("Environment changed: learning starts over"));
}

void MainWindow::showError(const QString& message) {
    errorBanner_->showError(message);
    statusBar()->showMessage(message);
}

void MainWindow::onRunFailed(const QString& message) {
    fullSpeed_ = false;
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
    // While running every frame is drawn (the ~30 fps the issue asks for); when idle only a changed one.
    if (running || snapshot.steps != shownSteps_ || running != shownRunning_) {
        valueTable_->showSnapshot(snapshot, session_.model(), session_.rows(), session_.cols());
        runControls_->showCounters(snapshot.steps + stepOffset_, snapshot.episodes + episodeOffset_);
        robotView_->showSnapshot(session_.animation(), snapshot, session_.cols());
        showQAction_->setEnabled(valueTable_->hasQ());
        shownSteps_ = snapshot.steps;
    }
    // The curves take every new metric row; they redraw a few times a second, and at once when the run stops.
    curves_->pull(session_.runner(), snapshot.steps, snapshot.episodes, !running);
    // The robot's move is interpolated over the frames after its step arrived.
    if (robotView_->isMoving()) robotView_->update();
    if (running != shownRunning_) runControls_->setRunning(running);
    shownRunning_ = running;
}

}  // namespace crawlerlab::gui

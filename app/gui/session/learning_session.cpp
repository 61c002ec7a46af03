// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/session/learning_session.h"

#include <utility>

#include "sdk/plugin/plugin_factory.h"
#include "sdk/plugin/script_agent.h"

namespace crawlerlab::gui {

namespace {
bool hasTerminal(const World* world) {
    if (!world) return false;
    for (core::CellKind kind : world->cells)
        if (kind == core::CellKind::Terminal) return true;
    return false;
}

// `agent` refused a world without a model with `reason`: why, and what can learn there instead.
QString needsModelMessage(const QString& agent, const QString& environment, const QString& reason) {
    return LearningSession::tr(
               "%1 cannot learn on %2: %3, and this environment has none. Choose Q-learning or SARSA, which "
               "learn without one.")
        .arg(agent, environment, reason);
}
}  // namespace

LearningSession::LearningSession(const QStringList& pluginFolders, QObject* parent)
    : QObject(parent), runner_(std::make_unique<Runner>()) {
    if (!pluginFolders.isEmpty()) registry_.setSearchPaths(pluginFolders);
    registry_.scan();
    // The runner signals from its own thread; a queued connection brings the message to the GUI thread.
    connect(runner_.get(), &Runner::failed, this, &LearningSession::failed, Qt::QueuedConnection);
}

LearningSession::~LearningSession() {
    // The runner's thread uses the plugins' code: stop it before the registry unloads them.
    runner_->pause();
    runner_->waitForIdle();
    runner_.reset();
}

bool LearningSession::start(const SessionChoice& choice, QString* error) {
    const QString portKey = QStringLiteral("port");
    const QString port = choice.environmentParameters.value(portKey).toString();
    if (!started_ || port.isEmpty() || choice_.environmentParameters.value(portKey).toString() != port)
        return startNow(choice, error);
    // A robot's port opens once: the run that holds it lets go first, and starts over should the new one fail.
    runner_->release();
    if (startNow(choice, error)) return true;
    if (!restoring_) {
        const QString message = error ? *error : QString();
        restoring_ = true;
        started_ = startNow(choice_, nullptr);
        restoring_ = false;
        if (error) *error = message;
    }
    return false;
}

bool LearningSession::startNow(const SessionChoice& choice, QString* error) {
    EnvironmentPlugin* environmentPlugin = registry_.environmentPlugin(choice.environmentId);
    if (!environmentPlugin) {
        if (error) *error = tr("The environment plugin \"%1\" is not loaded").arg(choice.environmentId);
        return false;
    }
    AgentPlugin* agentPlugin = registry_.agentPlugin(choice.agentId);
    if (!agentPlugin) {
        if (error) *error = tr("The algorithm plugin \"%1\" is not loaded").arg(choice.agentId);
        return false;
    }
    std::unique_ptr<Environment> environment =
        createEnvironment(*environmentPlugin, choice.environmentId, choice.environmentParameters, choice.seed, error);
    if (!environment) return false;
    // A script's parameters are its own: read from the file now, as the agent will read it.
    ParameterDescriptions agentDescriptions = agentPlugin->parameters();
    const QString script = choice.agentParameters.value(QLatin1String(scriptFileKey())).toString();
    if (ScriptAgentPlugin* scripts = registry_.scriptAgentPlugin(choice.agentId); scripts && !script.isEmpty()) {
        const std::optional<ParameterDescriptions> described = scripts->scriptParameters(script, error);
        if (!described) return false;
        agentDescriptions = *described;
    }
    std::unique_ptr<Agent> agent =
        createAgent(*agentPlugin, choice.agentId, choice.agentParameters, choice.seed, error);
    if (!agent) {
        // Named as the parameter editor shows them.
        if (error) *error = namedByLabels(*error, agentDescriptions);
        return false;
    }
    // Probed with its own model: an environment that takes it back takes edited worlds too. Through a stepper,
    // so that a plugin that throws here is named like one that throws while learning.
    Stepper probe;
    probe.attach(*environment, *agent, 0, {choice.agentId, choice.environmentId, QString()});
    bool editable = false;
    if (const World* own = environment->model()) {
        const World copy = *own;
        editable = probe.replaceModel(copy, nullptr);
    }
    if (choice.world && !probe.replaceModel(*choice.world, error)) {
        if (error && error->isEmpty())
            *error = tr("The environment \"%1\" cannot take an edited world").arg(choice.environmentId);
        return false;
    }

    // The model is copied so the views can read it while the runner owns the environment.
    const int rows = environment->rows(), cols = environment->cols();
    std::optional<World> model;
    if (environment->model()) model = *environment->model();
    const EnvironmentAnimation* animation = environment->animation();
    RunnerOptions options;
    // An episodic world restarts after reaching a terminal; a step limit keeps a trapped agent from
    // looping forever. The crawler never ends an episode.
    if (hasTerminal(environment->model())) options.episodeStepLimit = 1000;
    options.names = {choice.agentId, choice.environmentId, QString()};
    // As often as the window redraws (every 25 ms), so most frames get a fresh snapshot.
    options.publishIntervalMs = 25;
    const bool modelFree = !environment->model();
    const QString environmentName = environmentPlugin->name();
    if (!runner_->setup(std::move(environment), std::move(agent), options, error)) {
        // Said plainly: which algorithm cannot learn here, and why not, and what can.
        if (modelFree && error) *error = needsModelMessage(agentPlugin->name(), environmentName, *error);
        // The runner was left without an agent: bring back the previous choice, so the window keeps a working
        // run (starting over: the runner had already let go of what it learned).
        // restoring_ stops the recursion should the previous run now fail too.
        if (started_ && !restoring_) {
            const QString message = error ? *error : QString();
            restoring_ = true;
            started_ = restart(nullptr);
            restoring_ = false;
            if (error) *error = message;
        }
        return false;
    }
    choice_ = choice;
    agentDescriptions_ = agentDescriptions;
    model_ = std::move(model);
    animation_ = animation;
    worldEditable_ = editable;
    rows_ = rows;
    cols_ = cols;
    started_ = true;
    // A new run counts from zero; bringing the previous one back after a failed start keeps its counts.
    if (!restoring_) earlierSteps_ = earlierEpisodes_ = 0;
    return true;
}

QString LearningSession::whyNotWithoutModel(const SessionChoice& choice, const QString& environmentName) const {
    AgentPlugin* plugin = registry_.agentPlugin(choice.agentId);
    if (!plugin) return {};
    QString error;
    std::unique_ptr<Agent> agent = createAgent(*plugin, choice.agentId, choice.agentParameters, choice.seed, &error);
    // An algorithm that cannot even be made says why when it is started; only a refused world is answered here.
    if (!agent) return {};
    // The paper's grid with every move allowed, and no model: what a robot gives an algorithm.
    EnvironmentInfo world;
    world.rows = world.cols = 5;
    world.availableActions = [](core::StateId) {
        return static_cast<core::ActionMask>((1u << core::kActionCount) - 1);
    };
    if (agent->reset(world, &error)) return {};
    return needsModelMessage(plugin->name(), environmentName, error);
}

void LearningSession::setEarlierCounts(long long steps, long long episodes) {
    earlierSteps_ = steps;
    earlierEpisodes_ = episodes;
    // A plugin's failure names its step as the counter shows it, counting on from the reopened session's.
    if (runner_) runner_->post([steps](Stepper& stepper) { stepper.setStepsBefore(steps); });
}

bool LearningSession::restart(QString* error) {
    const SessionChoice current = choice_;
    return start(current, error);
}

bool LearningSession::applyAgentParameters(const ParameterSet& parameters, QString* error) {
    if (!registry_.agentPlugin(choice_.agentId)) return false;
    const std::optional<ParameterSet> resolved = resolveParameters(agentDescriptions_, parameters, error);
    if (!resolved) {
        if (error) *error = namedByLabels(*error, agentDescriptions_);
        return false;
    }
    choice_.agentParameters = *resolved;
    const ParameterSet values = *resolved;
    runner_->post([values](Stepper& stepper) { stepper.setParameters(values, nullptr); });
    return true;
}

bool LearningSession::applyWorldEdit(const World& world, bool structural, bool* restarted, QString* error) {
    if (restarted) *restarted = false;
    if (!started_ || !worldEditable_) {
        if (error) *error = tr("This environment cannot take an edited world");
        return false;
    }
    if (structural || world.rows != rows_ || world.cols != cols_) {
        SessionChoice choice = choice_;
        choice.world = world;
        if (restarted) *restarted = true;
        return start(choice, error);
    }
    choice_.world = world;
    model_ = world;
    // The planners copy the model at reset(); the online learners keep their tables and meet the new rewards.
    const QString mode = choice_.agentParameters.value(QStringLiteral("mode")).toString();
    const bool replans = !mode.isEmpty() && mode != QLatin1String("online");
    runner_->post([world, replans](Stepper& stepper) {
        if (stepper.replaceModel(world, nullptr) && replans) stepper.resetAgent(nullptr);
    });
    return true;
}

void LearningSession::setWorldSource(const QString& key, const QString& source) {
    choice_.environmentParameters[key] = source;
    choice_.world.reset();
}

bool LearningSession::restoreTables(const AgentSnapshot& tables, QString* error) {
    auto result = std::make_shared<std::pair<bool, QString>>(false, QString());
    runner_->pause();
    runner_->waitForIdle();
    runner_->post([tables, result](Stepper& stepper) { result->first = stepper.restore(tables, &result->second); });
    runner_->waitForIdle();
    // Empty when the algorithm cannot take tables back at all (Agent::restore's default): the caller says so.
    if (!result->first && error) *error = result->second;
    return result->first;
}

bool LearningSession::canTakeTablesBack(const AgentSnapshot& tables) const {
    AgentPlugin* plugin = registry_.agentPlugin(choice_.agentId);
    if (!plugin || rows_ <= 0 || cols_ <= 0) return false;
    QString error;
    std::unique_ptr<Agent> agent = createAgent(*plugin, choice_.agentId, choice_.agentParameters, choice_.seed, &error);
    if (!agent) return false;
    EnvironmentInfo world;
    world.rows = rows_;
    world.cols = cols_;
    world.model = model();
    if (model_) {
        const core::GridWorld view = model_->view();
        world.availableActions = [view](core::StateId s) { return core::availableActions(view, s); };
    } else {
        world.availableActions = [](core::StateId) {
            return static_cast<core::ActionMask>((1u << core::kActionCount) - 1);
        };
    }
    try {
        return agent->reset(world, &error) && agent->restore(tables, &error);
    } catch (...) {
        return false;  // a plugin's bug shows when the session is reopened, with its message
    }
}

ParameterSet classroomEnvironmentDefaults(const EnvironmentPlugin& plugin) {
    ParameterSet values = defaultParameters(plugin.parameters());
    if (values.contains(QStringLiteral("rows")) && values.contains(QStringLiteral("cols"))) {
        values[QStringLiteral("rows")] = 5;
        values[QStringLiteral("cols")] = 5;
    }
    return values;
}

ParameterSet classroomAgentDefaults(const AgentPlugin& plugin) {
    const ParameterDescriptions descriptions = plugin.parameters();
    ParameterSet values = defaultParameters(descriptions);
    if (values.contains(QStringLiteral("gamma"))) values[QStringLiteral("gamma")] = 0.95;
    return values;
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What the window learns with: the plugin registry, the chosen environment and
// agent plugins with their parameters and seed, and the sdk Runner that runs
// them on its own thread. The window only reads snapshots and sends commands;
// no learning happens here (docs/architecture.md: the GUI holds no learning logic).
#include <QObject>
#include <QStringList>
#include <memory>
#include <optional>

#include "app/gui/session/session_choice.h"
#include "sdk/plugin/registry.h"
#include "sdk/runner/runner.h"
#include "sdk/world.h"

namespace crawlerlab::gui {

class LearningSession : public QObject {
    Q_OBJECT

public:
    /** Scans `pluginFolders`, or the registry's default folders (next to the executable) when empty. */
    explicit LearningSession(const QStringList& pluginFolders = {}, QObject* parent = nullptr);
    ~LearningSession() override;

    PluginRegistry& registry() { return registry_; }
    const PluginRegistry& registry() const { return registry_; }
    Runner& runner() { return *runner_; }

    /**
     * Builds the environment and agent of `choice` and hands them to the runner,
     * which starts from nothing. On failure returns false with a one-line
     * `error` and the previous run stays as it was (on a robot's port, which opens once, it starts over).
     */
    bool start(const SessionChoice& choice, QString* error);

    /** Rebuilds the current choice: what was learned is forgotten, the seed applies again. */
    bool restart(QString* error);

    /**
     * Why the algorithm of `choice` cannot learn on `environmentName`, an environment without a model (a robot),
     * and what can; empty when it can. The algorithm itself is asked: made and reset on a grid without a model.
     */
    QString whyNotWithoutModel(const SessionChoice& choice, const QString& environmentName) const;

    const SessionChoice& choice() const { return choice_; }
    /**
     * The parameters of the algorithm in use: its plugin's, or for a plugin that runs scripts (the python
     * plugin), its own and those its script describes, as read at start().
     */
    const ParameterDescriptions& agentDescriptions() const { return agentDescriptions_; }
    bool isStarted() const { return started_; }

    /** The grid of the environment in use. */
    int rows() const { return rows_; }
    int cols() const { return cols_; }

    /** A copy of the environment's model taken at start(); null when it has none (a real robot). */
    const World* model() const { return model_ ? &*model_ : nullptr; }

    /** The environment's robot animation, or null; valid until the next start(). */
    const EnvironmentAnimation* animation() const { return animation_; }

    /** The environment takes edited worlds (Environment::replaceModel). */
    bool isWorldEditable() const { return worldEditable_; }

    /**
     * Applies the editor's `world`. Rewards only (`structural` false, same size):
     * between two steps, and what was learned stays, since the learners meet the
     * new rewards as they act (the paper's online value iteration re-learns R);
     * the planner modes of value iteration plan again from the new model. Any
     * other change starts learning over on the edited world. False and `error` when
     * the environment cannot take it; `restarted` tells which happened.
     */
    bool applyWorldEdit(const World& world, bool structural, bool* restarted, QString* error);

    /** After a save: the environment parameter `key` names `source` now, and the world is no longer "edited". */
    void setWorldSource(const QString& key, const QString& source);

    /**
     * Gives the agent learned tables back (Agent::restore); waits for the runner. False with the agent's reason
     * in `error`, or an empty one when the agent cannot take tables back at all.
     */
    bool restoreTables(const AgentSnapshot& tables, QString* error);

    /**
     * Whether the algorithm in use can take `tables` back (a session saved now, reopened): a new one of it is
     * made, reset on this grid and asked to restore them. The neural V-function cannot: its network is not in
     * the tables.
     */
    bool canTakeTablesBack(const AgentSnapshot& tables) const;

    /**
     * A reopened session's steps and episodes, counted before this run: the counters shown and saved go on
     * from them. A start() that succeeds counts from zero again.
     */
    void setEarlierCounts(long long steps, long long episodes);
    long long earlierSteps() const { return earlierSteps_; }
    long long earlierEpisodes() const { return earlierEpisodes_; }

    /**
     * Changes agent parameters between two steps of a run (or at once when idle).
     * They are checked here first, so a bad value never reaches the agent.
     */
    bool applyAgentParameters(const ParameterSet& parameters, QString* error);

signals:
    /** A plugin failed and the run stopped (Runner::failed, delivered on the GUI thread). */
    void failed(const QString& message);

private:
    /** start() once the port `choice` needs is free. */
    bool startNow(const SessionChoice& choice, QString* error);

    PluginRegistry registry_;
    std::unique_ptr<Runner> runner_;
    SessionChoice choice_;
    ParameterDescriptions agentDescriptions_;
    std::optional<World> model_;
    const EnvironmentAnimation* animation_ = nullptr;
    bool worldEditable_ = false;
    bool started_ = false;
    bool restoring_ = false;
    int rows_ = 0;
    int cols_ = 0;
    long long earlierSteps_ = 0;
    long long earlierEpisodes_ = 0;
};

/**
 * The parameters the window starts an algorithm with: the plugin's defaults, but
 * γ = 0.95 where it has a discount, because the default world (the paper's flat
 * surface) has its optimal 10-step gait only from γ = 0.95 on (the paper's oracle,
 * tests/sdk/world_oracle_paper_test.cpp: γ = 0.9 settles on an 8-step gait of average reward 0.375).
 */
ParameterSet classroomAgentDefaults(const AgentPlugin& plugin);

/**
 * The parameters the window starts an environment with: the plugin's defaults, but the paper's 5 x 5 grid where
 * it has a size of its own (the kinematic crawler, 9 x 13 by default, stays readable on a projector that way; the
 * form offers larger grids).
 */
ParameterSet classroomEnvironmentDefaults(const EnvironmentPlugin& plugin);

}  // namespace crawlerlab::gui

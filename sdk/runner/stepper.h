// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// One learning step of an agent on an environment, synchronously: act, step, learn, and the episode's end (a
// terminal, the episode step limit, a dead end). Every loop in CrawlerLab goes through it — the Runner on its
// thread (the GUI and `crawlerlab-cli learn`), each run of an experiment, the benchmarks — so a plugin that
// misbehaves stops each of them with the same words. It owns no thread and no objects: it borrows the pair.
//
// Every call into a plugin goes through here and is checked: an exception, an action that is not one or is not
// available, a state outside the grid, a reward or value that is not a number, a snapshot whose tables do not
// fit the grid. Each failure is one line naming where (the step), which plugin and what it did.
#include <QCoreApplication>
#include <QString>

#include "sdk/plugin/agent.h"
#include "sdk/plugin/plugin_call_board.h"
#include "sdk/runner/metric_log.h"

namespace crawlerlab {

/** What one Stepper::step() did; the step's and the episode's rows are in the log it wrote. */
struct StepReport {
    enum class Status : unsigned char {
        Learned,  ///< a transition was taken, learned and logged
        DeadEnd,  ///< the state had no action: the episode ended without a step, the environment was reset
        Failed,   ///< a plugin failed; Stepper::failure() says how, and the run must stop
    };
    Status status = Status::Failed;
    bool episodeEnded = false;  ///< an episode ended with this call: its row is the log's last episode
    Transition transition;      ///< what was learned (Learned only)
    StepInfo info;              ///< what the agent reported after learning (Learned only)
};

/** The plugins' ids, for the messages ("the agent qlearning ..."); empty ones are left out. */
struct PluginNames {
    QString agent;
    QString environment;
    QString run;  ///< which run of several (an experiment's "0.5, seed 3"): the watching process names it
};

class CRAWLERLAB_SDK_EXPORT Stepper {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::Stepper)

public:
    Stepper() = default;

    /**
     * Works on `environment` and `agent` from now on (they must outlive their use here). An episode is cut
     * off after `episodeStepLimit` steps; 0 for never (the crawler's task has no end).
     */
    void attach(Environment& environment, Agent& agent, long long episodeStepLimit, const PluginNames& names = {});

    /**
     * Prepares the agent for the environment (Agent::reset) and puts the environment at its start.
     * Returns false and sets `error` when the agent refuses the environment or a plugin fails (then
     * failure() says the same).
     */
    bool begin(QString* error);

    /** One step, recorded in `log` (its steps() numbers the steps in the messages). */
    StepReport step(MetricLog& log);

    /**
     * The agent's snapshot, for views and measurements between steps. Returns false and sets failure() when
     * the agent throws or its tables do not fit the grid; `out` is then left empty.
     */
    bool snapshot(AgentSnapshot& out);

    // Between two steps (the Runner's posted tasks): the plugin calls a view or an editor makes, guarded the
    // same way. Each returns false when the plugin refuses (its reason in `error`) or fails (failure() says
    // how, and the run must stop).

    /** Agent::setParameters. */
    bool setParameters(const ParameterSet& parameters, QString* error);
    /** Agent::restore, after which the agent goes on from the tables of `snapshot`. */
    bool restore(const AgentSnapshot& snapshot, QString* error);
    /** Environment::replaceModel (a world edit); the episode goes on where it is. */
    bool replaceModel(const World& world, QString* error);
    /** Agent::reset alone: the agent plans again on the environment as it is now; the episode goes on. */
    bool resetAgent(QString* error);

    /** Marks each plugin call in `live` too, for a window that watches for a call standing still. */
    void showCallsIn(plugin_calls::LiveCall* live) { marks_.showIn(live); }

    /** The environment, for reading (its model); only between steps. */
    const Environment& environment() const { return *environment_; }

    /** Where the next action will be taken. */
    core::StateId state() const { return state_; }
    long long episodeSteps() const { return episodeSteps_; }

    /** Steps done before this run began (a reopened session's): the messages count on from them, as the
     * window's counter does. attach() sets them back to 0. */
    void setStepsBefore(long long steps) { stepsBefore_ = steps; }

    /** Why the last call failed, one line for the student; empty while all is well. */
    const QString& failure() const { return failure_; }
    /** Forgets the last failure: the Runner calls this before each posted task, to see whether it failed. */
    void clearFailure() { failure_.clear(); }

    /** Where a run is, in the messages' words: "after step 4" (also while step 5 runs: the steps done, as a counter
     * shows them), "in the first step", "at the start", "before the first step". */
    static QString whereText(plugin_calls::Phase phase, long long step);
    /** "the agent ID" / "the environment ID", as the messages name a plugin. */
    static QString pluginName(plugin_calls::Callee callee, const QString& id);

private:
    /** Which plugin call is under way: the message says who threw, in what. */
    struct Call {
        bool agent = true;
        const char* function = "";
    };
    /** Marks the plugin call about to be made: for the messages, and on the shared board (plugin_call_board.h). */
    void calling(bool agent, const char* function);
    plugin_calls::Phase phase(long long* step) const;
    StepReport failed(const QString& message);
    bool failBetween(const QString& message, QString* error);
    bool endEpisode(MetricLog& log);
    QString where() const;
    QString agentName() const;
    QString environmentName() const;
    QString stateName(core::StateId state) const;
    /** "down, right": the actions of `mask`, in their order. */
    static QString actionList(core::ActionMask mask);
    QString messageOfCurrentException() const;
    /** Why `snapshot` cannot be shown, given each state's `available` actions; empty when it can. */
    QString checkSnapshot(const AgentSnapshot& snapshot, const std::vector<core::ActionMask>& available) const;
    bool startEpisode();

    Environment* environment_ = nullptr;
    Agent* agent_ = nullptr;
    PluginNames names_;
    long long episodeStepLimit_ = 0;
    core::StateId state_ = core::kNoState;
    long long episodeSteps_ = 0;
    long long stepsBefore_ = 0;
    long long stepsLogged_ = 0;  ///< the log's steps (the counter's): "after step N" in a step and between steps
    bool inStep_ = false;        ///< during step(): "in the first step" rather than "before the first step"
    bool beginning_ = false;     ///< during begin(): "at the start"
    int states_ = 0;             ///< rows * cols once begin() succeeded; 0 before
    int cols_ = 0;
    Call call_;
    plugin_calls::CallMarks marks_;
    QString failure_;
};

}  // namespace crawlerlab

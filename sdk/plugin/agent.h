// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The agent side of the loop: act, learn from the transition, and a snapshot
// of what it believes (V(s), the policy with ties, optionally Q(s,a) and its
// learned reward table R(s,a)) for the views and charts.
#include <QString>
#include <QtPlugin>
#include <functional>
#include <memory>
#include <vector>

#include "sdk/plugin/environment.h"
#include "sdk/plugin/run_stopped.h"

namespace crawlerlab {

/** What an agent may know of its environment when it starts. */
struct EnvironmentInfo {
    int rows = 0;
    int cols = 0;
    /** The actions of any state, as Environment::availableActions(). */
    std::function<core::ActionMask(core::StateId)> availableActions;
    /** The environment's full model, or null; valid as long as the environment. */
    const World* model = nullptr;

    int stateCount() const { return rows * cols; }

    /** The info of `environment`, which must outlive it. */
    static EnvironmentInfo of(const Environment& environment) {
        EnvironmentInfo info;
        info.rows = environment.rows();
        info.cols = environment.cols();
        // An exception from the environment passes through the agent's call: it is marked as the environment's,
        // so that the message blames the plugin whose code threw, not the agent that asked.
        info.availableActions = [&environment](core::StateId s) {
            try {
                return environment.availableActions(s);
            } catch (const RunStopped&) {
                throw;
            } catch (const std::exception& e) {
                throw EnvironmentCallFailed("availableActions", e.what());
            } catch (...) {
                throw EnvironmentCallFailed("availableActions", nullptr);
            }
        };
        info.model = environment.model();
        return info;
    }
};

/** One step of experience. */
struct Transition {
    core::StateId state = core::kNoState;
    int action = -1;
    core::Value reward = 0;
    core::StateId next = core::kNoState;
    bool terminal = false;
};

/** A copy of the agent's belief; the optional vectors are empty when the agent has none. */
struct AgentSnapshot {
    std::vector<core::Value> values;       ///< V(s), one per state
    std::vector<core::ActionMask> policy;  ///< greedy actions per state, ties kept
    std::vector<core::Value> q;            ///< optional Q(s,a), states*4 at [s*4 + a]
    /// q is what the agent learns (Q-learning, SARSA); false when it is worked out from V as r(s,a) + γV(δ(s,a))
    /// (value iteration), which the views then do not offer as a Q table.
    bool learnsQ = false;
    std::vector<core::Value> rewards;       ///< optional learned R(s,a), states*4
    std::vector<core::ActionMask> visited;  ///< (s, a) pairs tried, one mask per state
    core::Value epsilon = 0;                ///< exploration rate of the next action
    core::Value bellmanResidual = 0;        ///< of the last learning step (sweep residual or |TD error|)
    long long steps = 0;                    ///< learning steps since reset()
};

/** What the runner records of every step; cheap to ask for, unlike a snapshot. */
struct StepInfo {
    core::Value epsilon = 0;   ///< exploration rate after the step (of the next action)
    core::Value residual = 0;  ///< the last learning step's Bellman residual or |TD error|
};

class Agent {
public:
    virtual ~Agent() = default;

    /**
     * Forgets everything and prepares for `environment`. Returns false and sets
     * `error` when the agent cannot work with it (e.g. it needs a model).
     */
    virtual bool reset(const EnvironmentInfo& environment, QString* error) = 0;

    /** The action to take in `state` (exploration included); -1 when it has none. */
    virtual int act(core::StateId state) = 0;

    virtual void learn(const Transition& transition) = 0;

    /** The episode ended (terminal, dead end or step limit); the next act() starts a new one. */
    virtual void endEpisode() {}

    virtual AgentSnapshot snapshot() const = 0;

    /** The last step's exploration rate and residual, asked for after every learn(). */
    virtual StepInfo stepInfo() const { return StepInfo(); }

    /** Applies parameters (checked against the plugin's descriptions); false and `error` when invalid. */
    virtual bool setParameters(const ParameterSet& parameters, QString* error) = 0;

    /** Seeds the agent's randomness; takes effect at the next reset(). */
    virtual void seed(uint32_t seed) = 0;

    /**
     * Takes back the learned tables of `snapshot` (V, learned R, Q, visited; as saved in a session
     * file) after reset() on an environment of the same size. The default cannot: returns false and
     * the agent keeps what it has.
     */
    virtual bool restore(const AgentSnapshot& snapshot, QString* error) {
        (void)snapshot;
        (void)error;
        return false;
    }
};

/** The factory a plugin exports: one per algorithm. */
class AgentPlugin {
public:
    virtual ~AgentPlugin() = default;

    /** Stable id used on the command line (`--algorithm ID`), e.g. "qlearning". */
    virtual QString id() const = 0;
    virtual QString name() const = 0;
    virtual ParameterDescriptions parameters() const = 0;

    /**
     * A new agent, owned by the caller; reset() it before use. Missing keys of
     * `parameters` take their defaults. Returns null and sets `error` on failure.
     */
    virtual std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const = 0;
};

}  // namespace crawlerlab

Q_DECLARE_INTERFACE(crawlerlab::AgentPlugin, CRAWLERLAB_AGENT_PLUGIN_IID)

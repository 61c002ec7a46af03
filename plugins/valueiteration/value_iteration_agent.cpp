// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "value_iteration_agent.h"

#include <QCoreApplication>
#include <algorithm>

#include "core/deterministic_model.h"
#include "divergence.h"
#include "sdk/plugin/exploration_parameters.h"
#include "sdk/plugin/run_stopped.h"

namespace crawlerlab {

using namespace core;

namespace {
// Values (or, online, the range of the rewards seen) past the float range: no divergence, a world whose numbers
// floats cannot hold. `solve` says the same.
const char kOverflow[] = "the values left the float range (±3.4e38): scale the rewards down";
}  // namespace

ParameterDescriptions ValueIterationAgent::parameterDescriptions() {
    ParameterDescriptions descriptions = {
        ParameterDescription::real(
            QStringLiteral("gamma"), QCoreApplication::translate("ValueIterationAgent", "Discount γ"), 0.9, 0, 1,
            QCoreApplication::translate("ValueIterationAgent",
                                        "Weight of future rewards; the paper's flat surface needs 0.95 "
                                        "for the optimal gait")),
        ParameterDescription::real(
            QStringLiteral("epsilon"), QCoreApplication::translate("ValueIterationAgent", "Exploration ε"), 0.1, 0, 1,
            QCoreApplication::translate("ValueIterationAgent",
                                        "Probability of a random action instead of the greedy one "
                                        "(online mode only)"))
            .onlyWhen(QStringLiteral("mode"), {QStringLiteral("online")})
            .onlyWhen(QStringLiteral("exploration"), exploration_parameters::epsilonRules()),
        ParameterDescription::choice(
            QStringLiteral("mode"), QCoreApplication::translate("ValueIterationAgent", "Mode"),
            {QStringLiteral("online"), QStringLiteral("planner"), QStringLiteral("evaluation")},
            QStringLiteral("online"),
            QCoreApplication::translate("ValueIterationAgent",
                                        "online: Algorithm 1, learn R(s,a), one sweep per action; "
                                        "planner: one sweep of the known model per step, act greedily; "
                                        "evaluation: one sweep evaluating the random policy per step, "
                                        "act uniformly at random")),
        ParameterDescription::choice(
            QStringLiteral("sweep"), QCoreApplication::translate("ValueIterationAgent", "Sweep"),
            {QStringLiteral("sync"), QStringLiteral("inplace")}, QStringLiteral("sync"),
            QCoreApplication::translate("ValueIterationAgent",
                                        "planner and evaluation: sync reads the previous sweep's values "
                                        "(Jacobi), inplace the values already updated (Gauss-Seidel)"))
            .onlyWhen(QStringLiteral("mode"), {QStringLiteral("planner"), QStringLiteral("evaluation")}),
        ParameterDescription::real(
            QStringLiteral("theta"), QCoreApplication::translate("ValueIterationAgent", "Threshold θ"), 1e-4, 0, 1,
            QCoreApplication::translate("ValueIterationAgent",
                                        "planner and evaluation: no more sweeps once the Bellman residual "
                                        "falls under θ"))
            .onlyWhen(QStringLiteral("mode"), {QStringLiteral("planner"), QStringLiteral("evaluation")}),
    };
    // Online mode only: how Algorithm 1 chooses its action, and its optimistic initial rewards.
    for (ParameterDescription d : exploration_parameters::descriptions())
        descriptions += d.onlyWhen(QStringLiteral("mode"), {QStringLiteral("online")});
    descriptions += ParameterDescription::real(
                        QStringLiteral("initial_reward"),
                        QCoreApplication::translate("ValueIterationAgent", "Initial reward r₀"), 0, -1e6, 1e6,
                        QCoreApplication::translate(
                            "ValueIterationAgent",
                            "online mode: r(s,a) of every move not yet tried; above the rewards it is optimistic and "
                            "draws the agent to try it (Algorithm 1 has 0)"))
                        .onlyWhen(QStringLiteral("mode"), {QStringLiteral("online")});
    return descriptions;
}

bool ValueIterationAgent::setParameters(const ParameterSet& parameters, QString* error) {
    const std::optional<ParameterSet> p = resolveParameters(parameterDescriptions(), parameters, error);
    if (!p) return false;
    options_.gamma = static_cast<Value>(p->value(QStringLiteral("gamma")).toDouble());
    options_.epsilon.start = static_cast<Value>(p->value(QStringLiteral("epsilon")).toDouble());
    exploration_parameters::apply(*p, options_.epsilon, options_.exploration);
    options_.initialReward = static_cast<Value>(p->value(QStringLiteral("initial_reward")).toDouble());
    const QString mode = p->value(QStringLiteral("mode")).toString();
    mode_ = mode == QLatin1String("planner")      ? Mode::Planner
            : mode == QLatin1String("evaluation") ? Mode::Evaluation
                                                  : Mode::Online;
    sweepMode_ = p->value(QStringLiteral("sweep")).toString() == QLatin1String("inplace") ? SweepMode::InPlace
                                                                                          : SweepMode::Synchronous;
    theta_ = static_cast<Value>(p->value(QStringLiteral("theta")).toDouble());
    if (online_) online_->setOptions(options_);
    // A changed gamma or theta is a new problem: the planner sweeps again from its current values.
    if (planner_) planner_->setOptions(plannerOptions());
    return true;
}

PlannerOptions ValueIterationAgent::plannerOptions() const {
    PlannerOptions options;
    options.gamma = options_.gamma;
    options.mode = sweepMode_;
    options.backup = mode_ == Mode::Evaluation ? Backup::RandomPolicy : Backup::Optimal;
    options.theta = theta_;
    return options;
}

bool ValueIterationAgent::reset(const EnvironmentInfo& environment, QString* error) {
    if (!environment.model) {
        if (error)
            *error = QCoreApplication::translate("ValueIterationAgent",
                                                 "value iteration needs a model of the world, the moves δ(s,a)");
        return false;
    }
    online_.reset();
    planner_.reset();
    // A copy: the planner's view points into it, and world edits must not move it under a sweep.
    world_ = *environment.model;
    values_.assign(world_.stateCount(), 0);
    if (mode_ == Mode::Online)
        resetOnline();
    else
        resetPlanner();
    rng_.reseed(seed_);
    residual_ = 0;
    steps_ = 0;
    return true;
}

void ValueIterationAgent::resetOnline() {
    const StateId states = world_.stateCount();
    next_.assign(states * kActionCount, kNoState);
    rewards_.assign(next_.size(), 0);
    visited_.assign(states, 0);
    // Algorithm 1 knows the moves but not the rewards: the model's reward table is built and thrown away.
    std::vector<Value> knownRewards(next_.size());
    buildDeterministicModel(world_.view(), next_.data(), knownRewards.data());
    online_ =
        std::make_unique<OnlineValueIteration>(states, next_.data(), rewards_.data(), values_.data(), visited_.data());
    online_->setOptions(options_);
    // The counter rule's n(s,a) and VDBE's epsilon(s) live here, next to the tables; attached whatever the rule,
    // so that a rule changed between steps finds its storage.
    counts_.assign(next_.size(), 0);
    stateEpsilon_.assign(states, 0);
    online_->setExplorationStorage({counts_.data(), stateEpsilon_.data()});
}

void ValueIterationAgent::resetPlanner() {
    // The second buffer is kept even for in-place sweeps, so the sweep kind can change between sweeps.
    secondValues_.assign(values_.size(), 0);
    divergenceMarks_.assign(values_.size(), 0);
    next_.clear();
    rewards_.clear();
    visited_.clear();
    planner_ = std::make_unique<ValueIterationPlanner>(world_.view(), plannerOptions(), values_.data(),
                                                       secondValues_.data(), divergenceMarks_.data());
}

int ValueIterationAgent::act(StateId state) {
    if (!inRange(state)) return -1;
    if (online_) {
        const int action = online_->act(state, rng_);
        // No action where there are some: r + γV of every action is past the float range (V near 3.4e38, as
        // after a reward of 3.4e38), and infinities compare as nothing better.
        if (action < 0 && availableActions(world_.view(), state) != 0) throw RunStopped(kOverflow);
        return action;
    }
    if (planning()) return actPlanning(state);
    return -1;
}

int ValueIterationAgent::actPlanning(StateId state) {
    const GridWorld view = world_.view();
    if (mode_ == Mode::Evaluation) return rng_.pickAction(availableActions(view, state));
    // Greedy on the current V, the tie broken by the seeded rng (the documented tie rule for agents).
    return rng_.pickAction(greedyActions(view, planner_->values(), options_.gamma, state));
}

void ValueIterationAgent::learn(const Transition& transition) {
    if (planning()) {
        // The planner ignores the experience: it knows the model. A stopped planner (converged, diverging)
        // is left alone, as the GUI's "next iteration" of a converged planner changes nothing.
        ++steps_;
        if (planner_->stop() == StopReason::None) planner_->step();
        residual_ = planner_->residual();
        // The planner's own proof (core/divergence_proof.h), or values that are no longer finite.
        if (planner_->stop() == StopReason::Overflow) throw RunStopped(kOverflow);
        if (planner_->stop() == StopReason::Diverging)
            throw RunStopped(
                divergence::message(options_.gamma, planner_->divergence(), residual_).toUtf8().constData());
        return;
    }
    if (!online_ || transition.action < 0 || !inRange(transition.state)) return;
    residual_ = online_->learn(transition.state, transition.action, transition.reward);
    // Rewards of ±3e38 have a range (the optimism's unit) that a float cannot hold, though V may be finite.
    if (!isFiniteValue(residual_)) throw RunStopped(kOverflow);
    if (options_.gamma >= 1 && divergence::onlineValuesUnbounded(values_, rewards_, options_.initialReward))
        throw RunStopped(
            divergence::message(options_.gamma, divergence::direction(values_), residual_).toUtf8().constData());
}

StepInfo ValueIterationAgent::stepInfo() const {
    StepInfo info;
    info.residual = residual_;
    // The random policy of evaluation explores always, the planner never.
    if (online_) info.epsilon = online_->epsilonNow();
    if (planning()) info.epsilon = mode_ == Mode::Evaluation ? 1 : 0;
    return info;
}

AgentSnapshot ValueIterationAgent::snapshot() const {
    if (planning()) return planningSnapshot();
    AgentSnapshot s;
    if (!online_) return s;
    s.values = values_;
    s.rewards = rewards_;
    s.visited = visited_;
    s.policy.resize(values_.size());
    for (StateId state = 0; state < static_cast<StateId>(values_.size()); ++state)
        s.policy[state] = online_->greedy(state);
    s.epsilon = online_->epsilonNow();
    s.bellmanResidual = residual_;
    s.steps = online_->steps();
    return s;
}

AgentSnapshot ValueIterationAgent::planningSnapshot() const {
    AgentSnapshot s;
    const GridWorld view = world_.view();
    const StateId states = world_.stateCount();
    const Value* values = planner_->values();
    s.values.assign(values, values + states);
    s.policy.resize(states);
    s.q.assign(states * kActionCount, 0);
    for (StateId state = 0; state < states; ++state) {
        const ActionMask available = availableActions(view, state);
        // An evaluated policy is the policy itself: every available action, equally likely.
        s.policy[state] = mode_ == Mode::Evaluation ? available : greedyActions(view, values, options_.gamma, state);
        for (int a = 0; a < kActionCount; ++a)
            if (hasAction(available, a))
                s.q[state * kActionCount + a] = actionValue(view, values, options_.gamma, state, a);
    }
    s.epsilon = stepInfo().epsilon;
    s.bellmanResidual = residual_;
    s.steps = steps_;
    return s;
}

bool ValueIterationAgent::restore(const AgentSnapshot& snapshot, QString* error) {
    if (snapshot.values.size() != values_.size() || (!online_ && !planning())) {
        if (error)
            *error =
                QCoreApplication::translate("ValueIterationAgent", "the saved values are for another number of states");
        return false;
    }
    if (online_ && (snapshot.rewards.size() != rewards_.size() || snapshot.visited.size() != visited_.size())) {
        if (error)
            *error = QCoreApplication::translate("ValueIterationAgent",
                                                 "the saved tables lack the learned rewards or visited marks");
        return false;
    }
    // Copied into the buffers the learners point at: they must not move.
    std::copy(snapshot.values.begin(), snapshot.values.end(), values_.begin());
    if (online_) {
        std::copy(snapshot.rewards.begin(), snapshot.rewards.end(), rewards_.begin());
        std::copy(snapshot.visited.begin(), snapshot.visited.end(), visited_.begin());
    } else if (secondValues_.size() == values_.size()) {
        std::copy(snapshot.values.begin(), snapshot.values.end(), secondValues_.begin());
    }
    return true;
}

}  // namespace crawlerlab

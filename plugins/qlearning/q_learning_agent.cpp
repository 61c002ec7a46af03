// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "q_learning_agent.h"

#include <QCoreApplication>
#include <algorithm>

#include "sdk/plugin/exploration_parameters.h"

namespace crawlerlab {

ParameterDescriptions QLearningAgent::parameterDescriptions() {
    ParameterDescriptions descriptions = {
        ParameterDescription::real(QStringLiteral("alpha"),
                                   QCoreApplication::translate("QLearningAgent", "Learning rate α"), 0.5, 0, 1,
                                   QCoreApplication::translate("QLearningAgent", "Step size of each update of Q(s,a)")),
        ParameterDescription::real(QStringLiteral("gamma"), QCoreApplication::translate("QLearningAgent", "Discount γ"),
                                   0.9, 0, 1,
                                   QCoreApplication::translate("QLearningAgent", "Weight of future rewards")),
        ParameterDescription::real(
            QStringLiteral("epsilon"), QCoreApplication::translate("QLearningAgent", "Exploration ε"), 0.1, 0, 1,
            QCoreApplication::translate("QLearningAgent", "Probability of a random action instead of the greedy one"))
            .onlyWhen(QStringLiteral("exploration"), exploration_parameters::epsilonRules()),
        ParameterDescription::choice(
            QStringLiteral("variant"), QCoreApplication::translate("QLearningAgent", "Variant"),
            {QStringLiteral("qlearning"), QStringLiteral("sarsa")}, QStringLiteral("qlearning"),
            QCoreApplication::translate("QLearningAgent",
                                        "qlearning: target max Q(s',·) (off-policy); "
                                        "sarsa: target Q(s',a') of the next action taken (on-policy)")),
    };
    descriptions += exploration_parameters::descriptions();
    descriptions += ParameterDescription::real(
        QStringLiteral("initial_value"), QCoreApplication::translate("QLearningAgent", "Initial value Q₀"), 0, -1e6,
        1e6,
        QCoreApplication::translate(
            "QLearningAgent",
            "Q(s,a) at the start; above the values to be learned it is optimistic (takes effect at the "
            "next reset)"));
    return descriptions;
}

bool QLearningAgent::setParameters(const ParameterSet& parameters, QString* error) {
    const std::optional<ParameterSet> p = resolveParameters(parameterDescriptions(), parameters, error);
    if (!p) return false;
    options_.alpha = static_cast<core::Value>(p->value(QStringLiteral("alpha")).toDouble());
    options_.gamma = static_cast<core::Value>(p->value(QStringLiteral("gamma")).toDouble());
    options_.epsilon.start = static_cast<core::Value>(p->value(QStringLiteral("epsilon")).toDouble());
    options_.sarsa = p->value(QStringLiteral("variant")).toString() == QLatin1String("sarsa");
    exploration_parameters::apply(*p, options_.epsilon, options_.exploration);
    options_.initialValue = static_cast<core::Value>(p->value(QStringLiteral("initial_value")).toDouble());
    if (learner_) learner_->setOptions(options_);
    return true;
}

bool QLearningAgent::reset(const EnvironmentInfo& environment, QString* error) {
    if (environment.stateCount() <= 0 || !environment.availableActions) {
        if (error)
            *error = QCoreApplication::translate("QLearningAgent",
                                                 "Q-learning needs an environment with states and their actions");
        return false;
    }
    environment_ = environment;
    q_.assign(environment.stateCount() * core::kActionCount, 0);
    visited_.assign(environment.stateCount(), 0);
    learner_ = std::make_unique<core::QLearning>(environment.stateCount(), q_.data(), visited_.data());
    learner_->setOptions(options_);
    // The counter rule's n(s,a) and VDBE's epsilon(s), attached whatever the rule so a rule changed between
    // steps finds its storage.
    counts_.assign(q_.size(), 0);
    stateEpsilon_.assign(visited_.size(), 0);
    learner_->setExplorationStorage({counts_.data(), stateEpsilon_.data()});
    // reset() again now the options are set: Q starts at the options' initial value.
    learner_->reset();
    rng_.reseed(seed_);
    lastError_ = 0;
    return true;
}

int QLearningAgent::act(core::StateId state) {
    if (!learner_ || !inRange(state)) return -1;
    return learner_->act(state, environment_.availableActions(state), rng_);
}

void QLearningAgent::learn(const Transition& t) {
    if (!learner_ || !inRange(t.state) || !inRange(t.next) || t.action < 0) return;
    lastError_ =
        learner_->learn(t.state, t.action, t.reward, t.next, environment_.availableActions(t.next), t.terminal, rng_);
}

void QLearningAgent::endEpisode() {
    if (learner_) learner_->endEpisode();
}

StepInfo QLearningAgent::stepInfo() const {
    StepInfo info;
    if (!learner_) return info;
    info.epsilon = learner_->epsilonNow();
    info.residual = lastError_ < 0 ? -lastError_ : lastError_;
    return info;
}

AgentSnapshot QLearningAgent::snapshot() const {
    AgentSnapshot s;
    if (!learner_) return s;
    const core::StateId states = static_cast<core::StateId>(visited_.size());
    s.values.resize(states);
    s.policy.resize(states);
    for (core::StateId state = 0; state < states; ++state) {
        const core::ActionMask available = environment_.availableActions(state);
        s.values[state] = learner_->stateValue(state, available);
        s.policy[state] = learner_->greedy(state, available);
    }
    s.q = q_;
    s.learnsQ = true;
    s.visited = visited_;
    s.epsilon = learner_->epsilonNow();
    s.bellmanResidual = lastError_ < 0 ? -lastError_ : lastError_;
    s.steps = learner_->steps();
    return s;
}

bool QLearningAgent::restore(const AgentSnapshot& snapshot, QString* error) {
    if (!learner_ || snapshot.q.size() != q_.size() || snapshot.visited.size() != visited_.size()) {
        if (error)
            *error = QCoreApplication::translate("QLearningAgent", "the saved Q table is for another number of states");
        return false;
    }
    // Copied into the buffers core::QLearning points at: they must not move.
    std::copy(snapshot.q.begin(), snapshot.q.end(), q_.begin());
    std::copy(snapshot.visited.begin(), snapshot.visited.end(), visited_.begin());
    return true;
}

}  // namespace crawlerlab

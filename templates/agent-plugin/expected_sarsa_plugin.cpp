// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A complete CrawlerLab algorithm plugin in one file: Expected SARSA
// (Sutton & Barto 2018, section 6.6) on a table Q(s,a). Copy this folder,
// then change the parts marked "Replace this"; docs/plugin-tutorial.md walks
// through it. The runner calls, for every step:
//   a = act(s); (environment steps) learn({s, a, r, s', terminal}); stepInfo()
// and snapshot() whenever a view wants to draw what the agent believes.
#include <QObject>
#include <cmath>
#include <vector>

#include "core/exploration.h"
#include "sdk/plugin/agent.h"

namespace crawlerlab {
namespace {

using core::ActionMask;
using core::kActionCount;
using core::StateId;
using core::Value;

// Replace this: the class name and the algorithm's state (here one table Q(s,a), states*4 values).
class ExpectedSarsaAgent : public Agent {
public:
    // Replace this: your parameters. The GUI builds its form and the CLI its options (--alpha, --gamma,
    // --epsilon, or --set key=value) from these descriptions; values arrive checked and typed.
    static ParameterDescriptions parameterDescriptions() {
        return {
            ParameterDescription::real(QStringLiteral("alpha"), QStringLiteral("Learning rate α"), 0.5, 0, 1,
                                       QStringLiteral("Step size of each update of Q(s,a)")),
            ParameterDescription::real(QStringLiteral("gamma"), QStringLiteral("Discount γ"), 0.9, 0, 1,
                                       QStringLiteral("Weight of future rewards")),
            ParameterDescription::real(QStringLiteral("epsilon"), QStringLiteral("Exploration ε"), 0.1, 0, 1,
                                       QStringLiteral("Probability of a random action instead of the greedy one")),
        };
    }

    bool setParameters(const ParameterSet& parameters, QString* error) override {
        // resolveParameters() checks types and ranges and fills in the defaults, so no parsing here.
        const std::optional<ParameterSet> p = resolveParameters(parameterDescriptions(), parameters, error);
        if (!p) return false;
        alpha_ = static_cast<Value>(p->value(QStringLiteral("alpha")).toDouble());
        gamma_ = static_cast<Value>(p->value(QStringLiteral("gamma")).toDouble());
        epsilon_ = static_cast<Value>(p->value(QStringLiteral("epsilon")).toDouble());
        return true;
    }

    void seed(uint32_t seed) override { seed_ = seed; }

    // Replace this: what your algorithm needs of the environment. Expected SARSA needs only the
    // states and their actions; a planner would check `environment.model` (null without a model).
    bool reset(const EnvironmentInfo& environment, QString* error) override {
        if (environment.stateCount() <= 0 || !environment.availableActions) {
            if (error) *error = QStringLiteral("Expected SARSA needs an environment with states and their actions");
            return false;
        }
        environment_ = environment;
        q_.assign(static_cast<size_t>(environment.stateCount()) * kActionCount, 0);
        visited_.assign(static_cast<size_t>(environment.stateCount()), 0);
        rng_.reseed(seed_);  // the same seed gives the same run, action for action
        steps_ = 0;
        residual_ = 0;
        return true;
    }

    // Replace this: how your agent chooses. Here epsilon-greedy on Q(s, .) with seeded tie-breaking.
    int act(StateId state) override {
        if (!inRange(state)) return -1;
        return core::epsilonGreedyAction(qOf(state), environment_.availableActions(state), epsilon_, rng_);
    }

    // Replace this: your update rule. Expected SARSA's target is the expectation of Q(s', .) under the
    // epsilon-greedy policy it follows, r + γ Σ_a' π(a'|s') Q(s',a'), instead of SARSA's sampled
    // Q(s',a') or Q-learning's max_a' Q(s',a').
    void learn(const Transition& t) override {
        if (!inRange(t.state) || t.action < 0 || t.action >= kActionCount) return;
        Value target = t.reward;
        if (!t.terminal && inRange(t.next)) target += gamma_ * expectedValue(t.next);
        Value& q = q_[static_cast<size_t>(t.state) * kActionCount + t.action];
        const Value error = target - q;
        q += alpha_ * error;
        visited_[static_cast<size_t>(t.state)] |= core::actionBit(t.action);
        residual_ = std::fabs(error);
        ++steps_;
    }

    StepInfo stepInfo() const override {
        StepInfo info;
        info.epsilon = epsilon_;
        info.residual = residual_;  // |TD error| of the last update, charted as the Bellman residual
        return info;
    }

    // What the views draw: V(s) = max_a Q(s,a), the greedy actions with every tie kept, Q itself.
    AgentSnapshot snapshot() const override {
        AgentSnapshot s;
        const StateId states = environment_.stateCount();
        s.values.resize(static_cast<size_t>(states));
        s.policy.resize(static_cast<size_t>(states));
        for (StateId state = 0; state < states && !q_.empty(); ++state) {
            const ActionMask available = environment_.availableActions(state);
            s.policy[state] = core::bestActions(qOf(state), available);
            const int best = core::firstAction(s.policy[state]);
            s.values[state] = best < 0 ? 0 : qOf(state)[best];
        }
        s.q = q_;
        s.learnsQ = true;  // the Q view shows Q as learned
        s.visited = visited_;
        s.epsilon = epsilon_;
        s.bellmanResidual = residual_;
        s.steps = steps_;
        return s;
    }

private:
    bool inRange(StateId state) const { return state >= 0 && state < static_cast<StateId>(visited_.size()); }
    const Value* qOf(StateId state) const { return &q_[static_cast<size_t>(state) * kActionCount]; }

    // Σ_a π(a|s) Q(s,a) for the epsilon-greedy π that act() follows: every available action has
    // ε/|A(s)|, and the tied-best actions share the remaining 1 - ε (epsilonGreedyAction() breaks
    // ties uniformly). A state without actions (a dead end) is worth 0.
    Value expectedValue(StateId state) const {
        const ActionMask available = environment_.availableActions(state);
        const ActionMask best = core::bestActions(qOf(state), available);
        const int actions = core::actionCount(available), bestCount = core::actionCount(best);
        if (actions == 0 || bestCount == 0) return 0;
        Value expected = 0;
        for (int a = 0; a < kActionCount; ++a) {
            if (!core::hasAction(available, a)) continue;
            Value p = epsilon_ / static_cast<Value>(actions);
            if (core::hasAction(best, a)) p += (1 - epsilon_) / static_cast<Value>(bestCount);
            expected += p * qOf(state)[a];
        }
        return expected;
    }

    Value alpha_ = 0.5f, gamma_ = 0.9f, epsilon_ = 0.1f;
    uint32_t seed_ = 1;
    core::Rng rng_;
    EnvironmentInfo environment_;
    std::vector<Value> q_;
    std::vector<ActionMask> visited_;
    Value residual_ = 0;
    long long steps_ = 0;
};

}  // namespace

// The factory Qt loads. Replace this: the class name, id() and name() (keep them equal to plugin.json's
// "id" and "name"), and the agent class create() makes. The IID and Q_INTERFACES stay as they are.
class ExpectedSarsaPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "plugin.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("expected-sarsa"); }
    QString name() const override { return QStringLiteral("Expected SARSA (template)"); }
    ParameterDescriptions parameters() const override { return ExpectedSarsaAgent::parameterDescriptions(); }

    std::unique_ptr<Agent> create(const ParameterSet& parameters, QString* error) const override {
        auto agent = std::make_unique<ExpectedSarsaAgent>();
        if (!agent->setParameters(parameters, error)) return nullptr;
        return agent;
    }
};

}  // namespace crawlerlab

// moc's output for the Q_OBJECT class above, which lives in this .cpp rather than in a header.
#include "expected_sarsa_plugin.moc"

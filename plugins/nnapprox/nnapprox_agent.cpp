// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "nnapprox_agent.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <limits>

#include "sdk/world.h"

namespace crawlerlab {

using namespace core;

namespace {

// `label` and `help` are marked with QT_TRANSLATE_NOOP("NnApproxAgent", ...) where these are called.
QString translated(const char* text) {
    return QCoreApplication::translate("NnApproxAgent", text);
}

ParameterDescription real(const char* key, const char* label, double value, double lo, double hi, const char* help) {
    return ParameterDescription::real(QString::fromUtf8(key), translated(label), value, lo, hi, translated(help));
}

ParameterDescription choice(const char* key, const char* label, const QStringList& choices, const char* value,
                            const char* help) {
    return ParameterDescription::choice(QString::fromUtf8(key), translated(label), choices, QString::fromUtf8(value),
                                        translated(help));
}

}  // namespace

ParameterDescriptions NnApproxAgent::parameterDescriptions() {
    return {
        choice("mode", QT_TRANSLATE_NOOP("NnApproxAgent", "Mode"), {"fitted", "online"}, "fitted",
               QT_TRANSLATE_NOOP(
                   "NnApproxAgent",
                   "fitted: one iteration of fitted value iteration on the known model per step, act greedily; "
                   "online: Algorithm 1 with the network for the table, learn R(s,a), one iteration per action")),
        real("gamma", QT_TRANSLATE_NOOP("NnApproxAgent", "Discount γ"), 0.95, 0, 1,
             QT_TRANSLATE_NOOP("NnApproxAgent", "Weight of future rewards; the flat surface needs 0.95")),
        real("epsilon", QT_TRANSLATE_NOOP("NnApproxAgent", "Exploration ε"), 0.1, 0, 1,
             QT_TRANSLATE_NOOP("NnApproxAgent", "online: probability of a random action instead of the greedy one"))
            .onlyWhen(QStringLiteral("mode"), {QStringLiteral("online")}),
        ParameterDescription::text(
            QStringLiteral("hidden"), QCoreApplication::translate("NnApproxAgent", "Hidden layers"),
            QStringLiteral("16"),
            QCoreApplication::translate("NnApproxAgent",
                                        "Units per hidden layer, e.g. 16 or 16,16 (on the command line "
                                        "16x16); empty for a linear network")),
        choice("activation", QT_TRANSLATE_NOOP("NnApproxAgent", "Activation"), {"tanh", "logistic"}, "tanh",
               QT_TRANSLATE_NOOP("NnApproxAgent", "The hidden layers' activation function; the output is linear")),
        choice("encoding", QT_TRANSLATE_NOOP("NnApproxAgent", "State encoding"), {"onehot", "rbf", "scaled"}, "onehot",
               QT_TRANSLATE_NOOP("NnApproxAgent",
                                 "onehot: one input per cell; rbf: a Gaussian centred on every cell; "
                                 "scaled: (row, col) mapped onto [-1, 1]")),
        real("rbf_width", QT_TRANSLATE_NOOP("NnApproxAgent", "RBF width"), 1.0, 0.05, 100,
             QT_TRANSLATE_NOOP("NnApproxAgent", "rbf: the Gaussians' standard deviation, in cells"))
            .onlyWhen(QStringLiteral("encoding"), {QStringLiteral("rbf")}),
        choice(
            "trainer", QT_TRANSLATE_NOOP("NnApproxAgent", "Training"), {"irprop+", "irprop-", "backprop"}, "irprop+",
            QT_TRANSLATE_NOOP("NnApproxAgent",
                              "irprop+ / irprop-: resilient propagation (Riedmiller & Braun 1992; Igel & Hüsken 2000); "
                              "backprop: gradient descent with momentum")),
        real("learning_rate", QT_TRANSLATE_NOOP("NnApproxAgent", "Learning rate η"), 0.05, 0, 10,
             QT_TRANSLATE_NOOP("NnApproxAgent", "backprop: step along the negative gradient"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("backprop")}),
        real("momentum", QT_TRANSLATE_NOOP("NnApproxAgent", "Momentum α"), 0.9, 0, 0.999,
             QT_TRANSLATE_NOOP("NnApproxAgent", "backprop: share of the previous weight change kept"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("backprop")}),
        ParameterDescription::integer(
            QStringLiteral("epochs"), QCoreApplication::translate("NnApproxAgent", "Epochs per iteration"), 50, 1,
            100000,
            QCoreApplication::translate("NnApproxAgent", "Full-batch training epochs on each iteration's targets")),
        real("eta_plus", QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP η+"), 1.2, 1, 10,
             QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP: step-size growth while a gradient keeps its sign"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("irprop+"), QStringLiteral("irprop-")}),
        real("eta_minus", QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP η−"), 0.5, 0, 1,
             QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP: step-size shrink when a gradient changes sign"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("irprop+"), QStringLiteral("irprop-")}),
        real("delta0", QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP Δ0"), 0.1, 1e-9, 1000,
             QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP: initial step size of every weight"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("irprop+"), QStringLiteral("irprop-")}),
        real("delta_max", QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP Δmax"), 50, 1e-9, 1e6,
             QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP: largest step size"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("irprop+"), QStringLiteral("irprop-")}),
        real("delta_min", QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP Δmin"), 1e-6, 0, 1,
             QT_TRANSLATE_NOOP("NnApproxAgent", "RPROP: smallest step size"))
            .onlyWhen(QStringLiteral("trainer"), {QStringLiteral("irprop+"), QStringLiteral("irprop-")}),
    };
}

bool NnApproxAgent::parseHidden(const QString& text, std::vector<int>* sizes, QString* error) {
    sizes->clear();
    static const QRegularExpression separators(QStringLiteral("[,;x\\s]+"));
    for (const QString& part : text.split(separators, Qt::SkipEmptyParts)) {
        bool ok = false;
        const int units = part.toInt(&ok);
        if (!ok || units < 1 || units > 1024 || sizes->size() >= 8) {
            if (error)
                *error = QCoreApplication::translate("NnApproxAgent",
                                                     "parameter 'hidden': \"%1\" is not a list of up to 8 layer "
                                                     "sizes in [1, 1024], e.g. 16 or 16,16")
                             .arg(text);
            return false;
        }
        sizes->push_back(units);
    }
    return true;
}

bool NnApproxAgent::setParameters(const ParameterSet& parameters, QString* error) {
    const std::optional<ParameterSet> p = resolveParameters(parameterDescriptions(), parameters, error);
    if (!p) return false;
    const auto text = [&p](const char* key) { return p->value(QString::fromUtf8(key)).toString(); };
    const auto number = [&p](const char* key) { return p->value(QString::fromUtf8(key)).toDouble(); };
    std::vector<int> hidden;
    if (!parseHidden(text("hidden"), &hidden, error)) return false;
    if (number("delta_min") > number("delta_max")) {
        if (error)
            *error = QCoreApplication::translate("NnApproxAgent", "parameter 'delta_min': must not exceed delta_max");
        return false;
    }
    mode_ = text("mode") == QLatin1String("online") ? Mode::Online : Mode::Fitted;
    gamma_ = static_cast<Value>(number("gamma"));
    epsilon_ = static_cast<Value>(number("epsilon"));
    epochs_ = p->value(QStringLiteral("epochs")).toInt();
    network_.hidden = hidden;
    network_.activation = text("activation") == QLatin1String("logistic") ? Activation::Logistic : Activation::Tanh;
    const QString encoding = text("encoding");
    network_.encoding.kind = encoding == QLatin1String("scaled") ? Encoding::Scaled
                             : encoding == QLatin1String("rbf")  ? Encoding::Rbf
                                                                 : Encoding::OneHot;
    network_.encoding.rbfWidth = number("rbf_width");
    const QString trainer = text("trainer");
    trainer_.kind = trainer == QLatin1String("backprop")  ? TrainerKind::Backprop
                    : trainer == QLatin1String("irprop-") ? TrainerKind::IRpropMinus
                                                          : TrainerKind::IRpropPlus;
    trainer_.learningRate = number("learning_rate");
    trainer_.momentum = number("momentum");
    trainer_.etaPlus = number("eta_plus");
    trainer_.etaMinus = number("eta_minus");
    trainer_.delta0 = number("delta0");
    trainer_.deltaMax = number("delta_max");
    trainer_.deltaMin = number("delta_min");
    if (ready_) fitted_.setTrainerOptions(trainer_);
    return true;
}

bool NnApproxAgent::reset(const EnvironmentInfo& environment, QString* error) {
    if (!environment.model) {
        if (error)
            *error = QCoreApplication::translate("NnApproxAgent",
                                                 "the neural V-function needs a model of the world, the moves δ(s,a)");
        return false;
    }
    states_ = environment.model->stateCount();
    fitted_.reset(environment.model->view(), network_, trainer_, seed_);
    if (mode_ == Mode::Online) fitted_.forgetRewards();
    visited_.assign(mode_ == Mode::Online ? states_ : 0, 0);
    rng_.reseed(seed_);
    residual_ = 0;
    steps_ = 0;
    ready_ = true;
    return true;
}

int NnApproxAgent::act(StateId state) {
    if (!inRange(state)) return -1;
    const ActionMask available = fitted_.actions(state);
    if (available == 0) return -1;
    // Algorithm 1's epsilon-greedy (online); the tie among greedy actions broken by the seeded rng.
    if (mode_ == Mode::Online && rng_.uniform() < epsilon_) return rng_.pickAction(available);
    const ActionMask greedy = fitted_.greedy(state, gamma_);
    return rng_.pickAction(greedy ? greedy : available);
}

void NnApproxAgent::learn(const Transition& t) {
    if (!ready_) return;
    ++steps_;
    if (mode_ == Mode::Online) {
        if (t.action < 0 || t.action >= kActionCount || !inRange(t.state)) return;
        fitted_.setReward(t.state, t.action, t.reward);
        visited_[t.state] |= actionBit(t.action);
    }
    residual_ = fitted_.iterate(gamma_, epochs_);
    if (fitted_.diverged()) residual_ = std::numeric_limits<double>::quiet_NaN();
}

StepInfo NnApproxAgent::stepInfo() const {
    StepInfo info;
    info.epsilon = epsilonNow();
    info.residual = static_cast<Value>(residual_);
    return info;
}

AgentSnapshot NnApproxAgent::snapshot() const {
    AgentSnapshot s;
    if (!ready_) return s;
    s.values = fitted_.values();
    s.policy.resize(states_);
    s.q.assign(static_cast<size_t>(states_) * kActionCount, 0);
    const DeterministicModel model = fitted_.model();
    for (StateId state = 0; state < states_; ++state) {
        s.policy[state] = fitted_.greedy(state, gamma_);
        modelActionValues(model, s.values.data(), gamma_, state, &s.q[static_cast<size_t>(state) * kActionCount]);
    }
    if (mode_ == Mode::Online) {
        s.rewards = fitted_.rewards();
        s.visited = visited_;
    }
    s.epsilon = epsilonNow();
    s.bellmanResidual = static_cast<Value>(residual_);
    s.steps = steps_;
    return s;
}

}  // namespace crawlerlab

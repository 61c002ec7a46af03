// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What a student hands in for the planning assignments (assignments/value_iteration, policy_evaluation): an agent
// that plans on the environment's model when it is reset — `sweeps` sweeps from V = 0, synchronous or in place,
// of the optimal backup (VALUE_ITERATION 1) or of the equiprobable random policy's (0) — and shows V and the
// greedy actions with every tie. Written as a student would, from the world's outcomes only, in double precision;
// not with core's planner, which is what grades it. BUG makes one of the classic mistakes:
//   1 off by one: one sweep fewer than asked,  2 γ ignored (the backup never discounts),
//   3 the greedy policy lists only the first of tied actions.
#include <QObject>
#include <cmath>
#include <vector>

#include "core/grid_world.h"
#include "sdk/plugin/agent.h"
#include "sdk/world.h"

namespace crawlerlab::testing {

namespace {

class PlannerSolution : public Agent {
public:
    explicit PlannerSolution(const ParameterSet& p)
        : gamma_(p.value("gamma").toDouble()),
          sweeps_(p.value("sweeps").toInt()),
          inPlace_(p.value("mode").toString() == QLatin1String("inplace")) {}

    bool reset(const EnvironmentInfo& environment, QString* error) override {
        if (!environment.model) {
            *error = QStringLiteral("this agent plans: it needs the environment's model");
            return false;
        }
        world_ = environment.model->view();
        values_.assign(static_cast<size_t>(core::stateCount(world_)), 0.0);
        const int sweeps = BUG == 1 ? sweeps_ - 1 : sweeps_;
        for (int k = 0; k < sweeps; ++k) sweep();
        return true;
    }
    int act(core::StateId state) override { return core::firstAction(greedy(state)); }
    void learn(const Transition&) override {}
    AgentSnapshot snapshot() const override {
        AgentSnapshot s;
        for (size_t i = 0; i < values_.size(); ++i) {
            s.values.push_back(static_cast<core::Value>(values_[i]));
            const core::ActionMask best = greedy(static_cast<core::StateId>(i));
            s.policy.push_back(BUG == 3 && best ? core::actionBit(core::firstAction(best)) : best);
        }
        return s;
    }
    bool setParameters(const ParameterSet&, QString*) override { return true; }
    void seed(uint32_t) override {}

private:
    double q(core::StateId s, int a, const std::vector<double>& v) const {
        core::Outcome outcomes[core::kMaxOutcomes];
        const int n = core::transitionOutcomes(world_, s, a, outcomes);
        const double gamma = BUG == 2 ? 1.0 : gamma_;
        double sum = 0;
        for (int i = 0; i < n; ++i)
            sum += outcomes[i].probability * (outcomes[i].reward + gamma * v[static_cast<size_t>(outcomes[i].next)]);
        return sum;
    }

    double backup(core::StateId s, const std::vector<double>& v) const {
        const core::ActionMask available = core::availableActions(world_, s);
        if (!available) return 0;  // a terminal, a wall or a dead end: nothing follows
        double best = -HUGE_VAL, mean = 0;
        int count = 0;
        for (int a = 0; a < core::kActionCount; ++a) {
            if (!core::hasAction(available, a)) continue;
            const double value = q(s, a, v);
            best = std::max(best, value);
            mean += value;
            ++count;
        }
        return VALUE_ITERATION ? best : mean / count;
    }

    void sweep() {
        const std::vector<double> old = values_;
        for (core::StateId s = 0; s < core::stateCount(world_); ++s)
            values_[static_cast<size_t>(s)] = backup(s, inPlace_ ? values_ : old);
    }

    core::ActionMask greedy(core::StateId s) const {
        const core::ActionMask available = core::availableActions(world_, s);
        double best = -HUGE_VAL;
        for (int a = 0; a < core::kActionCount; ++a)
            if (core::hasAction(available, a)) best = std::max(best, q(s, a, values_));
        core::ActionMask ties = 0;
        for (int a = 0; a < core::kActionCount; ++a)
            if (core::hasAction(available, a) && q(s, a, values_) >= best - 1e-6 * std::max(1.0, std::fabs(best)))
                ties |= core::actionBit(a);
        return ties;
    }

    double gamma_;
    int sweeps_;
    bool inPlace_;
    core::GridWorld world_{};
    std::vector<double> values_;
};

}  // namespace

class PlannerSolutionPlugin : public QObject, public AgentPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CRAWLERLAB_AGENT_PLUGIN_IID FILE "planner_solution.json")
    Q_INTERFACES(crawlerlab::AgentPlugin)

public:
    QString id() const override { return QStringLiteral("test-planner-solution"); }
    QString name() const override { return QStringLiteral("Planner solution"); }
    ParameterDescriptions parameters() const override {
        return {ParameterDescription::real("gamma", "Discount", 0.9, 0, 1, "γ"),
                ParameterDescription::integer("sweeps", "Sweeps", 100, 0, 1000000, "sweeps from V = 0"),
                ParameterDescription::choice("mode", "Sweep", {"sync", "inplace"}, "sync", "how a sweep updates")};
    }
    std::unique_ptr<Agent> create(const ParameterSet& given, QString* error) const override {
        const std::optional<ParameterSet> p = resolveParameters(parameters(), given, error);
        if (!p) return nullptr;
        return std::make_unique<PlannerSolution>(*p);
    }
};

}  // namespace crawlerlab::testing

#include "planner_solution.moc"

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "reference_values.h"

#include <QCoreApplication>
#include <cmath>
#include <vector>

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// Exactly `sweeps` backups of every state from V = 0, in double precision. The planner's stop rules (a proof of
// divergence at γ = 1, float stalls) are for runs to convergence; a test that asks for k sweeps asks for the
// values after k sweeps, which exist whether or not the sweeps would converge. The outcomes of every (s, a) are
// listed once, so that 100 000 sweeps of a 64 x 64 world take seconds, not minutes.
std::vector<double> sweptValues(const World& world, core::Value gamma, core::Backup backup, core::SweepMode mode,
                                int sweeps) {
    struct Edge {
        size_t next;
        double probability, reward;
    };
    const core::GridWorld w = world.view();
    const core::StateId n = core::stateCount(w);
    std::vector<Edge> edges;
    std::vector<size_t> actionEnd;                         // where each listed action's edges end, per state in order
    std::vector<size_t> stateEnd(static_cast<size_t>(n));  // where each state's actions end in actionEnd
    for (core::StateId s = 0; s < n; ++s) {
        const core::ActionMask actions = core::availableActions(w, s);
        if (!core::isWall(w, s))
            for (int a = 0; a < core::kActionCount; ++a) {
                if (!core::hasAction(actions, a)) continue;
                core::Outcome out[core::kMaxOutcomes];
                const int count = core::transitionOutcomes(w, s, a, out);
                for (int o = 0; o < count; ++o)
                    edges.push_back(
                        {static_cast<size_t>(out[o].next), double(out[o].probability), double(out[o].reward)});
                actionEnd.push_back(edges.size());
            }
        stateEnd[static_cast<size_t>(s)] = actionEnd.size();
    }
    std::vector<double> v(static_cast<size_t>(n), 0.0), next(v.size(), 0.0);
    const bool inPlace = mode == core::SweepMode::InPlace;
    const double g = gamma;
    for (int k = 0; k < sweeps; ++k) {
        std::vector<double>& to = inPlace ? v : next;
        size_t action = 0, edge = 0;
        for (size_t s = 0; s < v.size(); ++s) {
            const size_t first = action;
            double best = 0, sum = 0;
            for (; action < stateEnd[s]; ++action) {
                double q = 0;
                for (; edge < actionEnd[action]; ++edge)
                    q += edges[edge].probability * (edges[edge].reward + g * v[edges[edge].next]);
                if (action == first || q > best) best = q;
                sum += q;
            }
            const size_t count = action - first;  // walls and terminals have none: their value stays 0
            to[s] = count == 0 ? 0 : backup == core::Backup::Optimal ? best : sum / static_cast<double>(count);
        }
        if (!inPlace) v.swap(next);
    }
    return v;
}

PlanReport converged(const World& world, core::Value gamma, core::Backup backup, core::SweepMode mode) {
    core::PlannerOptions o;
    o.gamma = gamma;
    o.backup = backup;
    o.mode = mode;
    o.theta = 1e-6f;
    o.maxSweeps = 100000;
    return planWorld(world, o);
}

// Why a planner run to convergence gives no reference; empty when it converged.
QString notConverged(const PlanReport& p, core::Value gamma) {
    if (p.stop == core::StopReason::Converged) return QString();
    if (p.stop == core::StopReason::Diverging && gamma >= 1)
        return Text::tr(
                   "at gamma 1 the planner's values diverge (the planner stopped after sweep %1): a state cannot reach "
                   "a terminal, "
                   "so its value has no limit; use a gamma below 1, a world whose states all reach a "
                   "terminal, or a values check after a fixed number of planner sweeps")
            .arg(p.sweeps);
    if (p.stop == core::StopReason::Overflow || p.stop == core::StopReason::Diverging)
        return Text::tr("the planner's values overflow the floating-point range (at sweep %1)").arg(p.sweeps);
    return Text::tr("the planner did not converge within %1 sweeps").arg(p.sweeps);
}

// Why no episode from the world's start can end (the start has no action, or no terminal or dead end can be
// reached from it); empty when one can. A test that runs episodes, or follows the greedy path to its end (every
// learning test), is impossible there: every student would fail it.
QString noEpisodeEnds(const GradingTest& test) {
    const World& w = test.world.world;
    const core::GridWorld g = w.view();
    const QString where = test.world.random ? randomWorldText(*test.world.random) : w.name;
    if (core::availableActions(g, w.start) == 0)
        return Text::tr("the start state of %1 has no action to take, so no episode can run; choose another world")
            .arg(where);
    std::vector<bool> seen(static_cast<size_t>(w.stateCount()), false);
    std::vector<core::StateId> open{w.start};
    seen[static_cast<size_t>(w.start)] = true;
    while (!open.empty()) {
        const core::StateId s = open.back();
        open.pop_back();
        const core::ActionMask actions = core::availableActions(g, s);
        if (core::isTerminal(g, s) || actions == 0) return QString();
        for (int a = 0; a < core::kActionCount; ++a) {
            core::Outcome out[core::kMaxOutcomes];
            const int n = core::transitionOutcomes(g, s, a, out);
            for (int k = 0; k < n; ++k)
                if (out[k].probability > 0 && !seen[static_cast<size_t>(out[k].next)]) {
                    seen[static_cast<size_t>(out[k].next)] = true;
                    open.push_back(out[k].next);
                }
        }
    }
    return Text::tr("from the start of %1 no terminal can be reached, so no episode ends; choose another world")
        .arg(where);
}

}  // namespace

core::Value plannerGamma(const GradingTest& test) {
    return test.gamma ? *test.gamma : 0.9f;
}

Reference referenceOf(const GradingTest& test) {
    const World& w = test.world.world;
    const core::Value gamma = plannerGamma(test);
    Reference r;
    if (test.check == CheckKind::Values && test.plannerSweeps > 0) {
        r.values = sweptValues(w, gamma, test.backup, test.sweep, test.plannerSweeps);
        for (double v : r.values)
            if (!std::isfinite(v)) {
                r.problem = Text::tr("the planner's values overflow after %1 sweeps").arg(test.plannerSweeps);
                break;
            }
    } else if (test.check == CheckKind::Values) {
        const PlanReport p = converged(w, gamma, test.backup, test.sweep);
        r.problem = notConverged(p, gamma);
        r.values.assign(p.values.begin(), p.values.end());
    } else if (test.check == CheckKind::Policy || test.optimalPath || test.optimalCycle) {
        r.optimal = converged(w, gamma, core::Backup::Optimal, core::SweepMode::Synchronous);
        r.problem = notConverged(r.optimal, gamma);
    }
    // The learning check follows the greedy path to a terminal, also after a number of steps: where none can be
    // reached every student fails, whatever the run.
    if (r.problem.isEmpty() && test.check == CheckKind::Learning) r.problem = noEpisodeEnds(test);
    return r;
}

std::vector<Reference> referencesOf(const Assignment& assignment) {
    std::vector<Reference> references;
    for (const GradingTest& t : assignment.tests) references.push_back(referenceOf(t));
    return references;
}

QString referenceProblem(const Assignment& assignment) {
    return referenceProblem(assignment, referencesOf(assignment));
}

QString referenceProblem(const Assignment& assignment, const std::vector<Reference>& references) {
    for (size_t i = 0; i < assignment.tests.size() && i < references.size(); ++i) {
        const Reference& r = references[i];
        if (!r.problem.isEmpty())
            return QStringLiteral("tests[%1] \"%2\": %3").arg(i).arg(assignment.tests[i].name, r.problem);
    }
    return QString();
}

}  // namespace crawlerlab::grading

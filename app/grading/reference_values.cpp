// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "reference_values.h"

#include <QCoreApplication>
#include <cmath>

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// Exactly `sweeps` backups of every state from V = 0, in double precision. The planner's stop rules (a proof of
// divergence at γ = 1, float stalls) are for runs to convergence; a test that asks for k sweeps asks for the
// values after k sweeps, which exist whether or not the sweeps would converge.
std::vector<double> sweptValues(const World& world, core::Value gamma, core::Backup backup, core::SweepMode mode,
                                int sweeps) {
    const core::GridWorld w = world.view();
    const core::StateId n = core::stateCount(w);
    std::vector<double> v(static_cast<size_t>(n), 0.0), next(v.size(), 0.0);
    const bool inPlace = mode == core::SweepMode::InPlace;
    for (int k = 0; k < sweeps; ++k) {
        std::vector<double>& to = inPlace ? v : next;
        for (core::StateId s = 0; s < n; ++s) {
            const size_t i = static_cast<size_t>(s);
            const core::ActionMask actions = core::availableActions(w, s);
            if (core::isWall(w, s) || !actions) {
                to[i] = 0;
                continue;
            }
            double best = 0, sum = 0;
            bool any = false;
            for (int a = 0; a < core::kActionCount; ++a) {
                if (!core::hasAction(actions, a)) continue;
                core::Outcome out[core::kMaxOutcomes];
                const int count = core::transitionOutcomes(w, s, a, out);
                double q = 0;
                for (int o = 0; o < count; ++o)
                    q += double(out[o].probability) *
                         (double(out[o].reward) + double(gamma) * v[static_cast<size_t>(out[o].next)]);
                if (!any || q > best) best = q;
                sum += q;
                any = true;
            }
            to[i] = backup == core::Backup::Optimal ? best : sum / core::actionCount(actions);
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
    if (p.stop == core::StopReason::Diverging)
        return Text::tr("the planner's values overflow the floating-point range (at sweep %1)").arg(p.sweeps);
    return Text::tr("the planner did not converge within %1 sweeps").arg(p.sweeps);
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
    return r;
}

QString referenceProblem(const Assignment& assignment) {
    for (size_t i = 0; i < assignment.tests.size(); ++i) {
        const Reference r = referenceOf(assignment.tests[i]);
        if (!r.problem.isEmpty())
            return QStringLiteral("tests[%1] \"%2\": %3").arg(i).arg(assignment.tests[i].name, r.problem);
    }
    return QString();
}

}  // namespace crawlerlab::grading

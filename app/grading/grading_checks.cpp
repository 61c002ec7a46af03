// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "grading_checks.h"

#include <QCoreApplication>
#include <cmath>

#include "core/bellman.h"
#include "reference_values.h"
#include "sdk/number_text.h"

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

QString cell(const World& w, core::StateId s) {
    return QStringLiteral("(%1,%2)").arg(s / w.cols).arg(s % w.cols);
}

QString num(double v) {
    if (std::isinf(v)) return v > 0 ? Text::tr("infinity") : Text::tr("minus infinity");
    return std::isfinite(v) ? QString::number(v, 'f', 4) : Text::tr("not a number");
}

// Values cross the agent interface as 32-bit floats (core::Value): a float carries about 7 digits, 0.004 at
// |V| = 40 000, and an agent's float sweeps round once per backup. So a value passes within the test's tolerance
// plus 2^-20 of its size (about 8 float steps); below |V| = 1000 that adds less than 0.001.
const double kFloatAllowance = 1.0 / 1048576.0;

QString actionNames(int mask) {
    QStringList names;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::hasAction(static_cast<core::ActionMask>(mask), a)) names << QLatin1String(core::actionName(a));
    return names.isEmpty() ? Text::tr("none") : names.join(QLatin1Char(' '));
}

// The value of a policy's listed actions (the mean over them), run until it converges.
PlanReport evaluatePolicy(const World& w, core::Value gamma, const core::ActionMask* policy) {
    core::PlannerOptions o;
    o.gamma = gamma;
    o.backup = core::Backup::GivenPolicy;
    o.policy = policy;
    o.theta = 1e-6f;
    o.maxSweeps = 100000;
    return planWorld(w, o);
}

// The tables must fit the world before anything reads them by state.
QString shapeProblem(const World& w, const RunResult& r) {
    if (r.values.size() != static_cast<size_t>(w.stateCount()) ||
        r.policy.size() != static_cast<size_t>(w.stateCount()))
        return Text::tr("the agent's tables do not fit the %1x%2 world").arg(w.rows).arg(w.cols);
    return QString();
}

QString checkValues(const GradingTest& t, const std::vector<double>& expected, const RunResult& r) {
    const World& w = t.world.world;
    int wrong = 0;
    core::StateId worst = core::kNoState;
    double worstError = -1;
    for (core::StateId s = 0; s < w.stateCount(); ++s) {
        if (w.cells[static_cast<size_t>(s)] == core::CellKind::Wall) continue;
        const double e = expected[static_cast<size_t>(s)];
        const double error = std::fabs(r.values[static_cast<size_t>(s)] - e);
        if (!(error <= t.tolerance + std::fabs(e) * kFloatAllowance)) {
            ++wrong;
            if (!(error <= worstError)) {
                worstError = std::isfinite(error) ? error : HUGE_VAL;
                worst = s;
            }
        }
    }
    if (wrong == 0) return QString();
    const size_t i = static_cast<size_t>(worst);
    QString why = Text::tr("V%1 = %2, expected %3 (tolerance %4); %5 of the values are off")
                      .arg(cell(w, worst), num(r.values[i]), num(expected[i]), shortestText(t.tolerance))
                      .arg(wrong);
    if (std::isinf(r.values[i]))
        why += Text::tr(" (values cross the agent interface as 32-bit floats: beyond 3.4e38 they become infinity)");
    return why;
}

QString checkPolicy(const GradingTest& t, const PlanReport& optimal, const RunResult& r) {
    const World& w = t.world.world;
    const core::GridWorld view = w.view();
    const core::Value gamma = *t.gamma;
    std::vector<core::ActionMask> policy(static_cast<size_t>(w.stateCount()));
    for (core::StateId s = 0; s < w.stateCount(); ++s) {
        const size_t i = static_cast<size_t>(s);
        const core::ActionMask available = core::availableActions(view, s);
        const core::ActionMask listed = static_cast<core::ActionMask>(r.policy[i]);
        if (r.policy[i] < 0 || r.policy[i] > 15)
            return Text::tr(
                       "in %1 the policy's action mask is %2, which holds bits that name no action (the "
                       "four actions are the bits 1, 2, 4, 8)")
                .arg(cell(w, s))
                .arg(r.policy[i]);
        if (listed & ~available)
            return Text::tr("in %1 the policy takes %2, but only %3 are available")
                .arg(cell(w, s), actionNames(r.policy[i]), actionNames(available));
        if (available && !listed) return Text::tr("the policy has no action in %1").arg(cell(w, s));
        policy[i] = listed;
        // Each action the agent lists must be worth the optimal value: "ties allowed" means any of them.
        const core::ActionMask best = core::greedyActions(view, optimal.values.data(), gamma, s);
        for (int a = 0; a < core::kActionCount; ++a) {
            if (!core::hasAction(listed, a)) continue;
            const double q = core::actionValue(view, optimal.values.data(), gamma, s, a);
            if (q < optimal.values[i] - t.tolerance)
                return Text::tr("in %1 the policy takes %2, worth %3; the best is %4 (%5)")
                    .arg(cell(w, s), QLatin1String(core::actionName(a)), num(q), num(optimal.values[i]),
                         actionNames(best));
        }
        if (t.allTies && listed != best)
            return Text::tr("in %1 the policy lists %2; the optimal actions are %3 (every tie is expected)")
                .arg(cell(w, s), actionNames(listed), actionNames(best));
    }
    // The policy's own value, by policy evaluation (the mean over its listed actions), against the optimum.
    const PlanReport own = evaluatePolicy(w, gamma, policy.data());
    if (own.stop != core::StopReason::Converged)
        return Text::tr(
                   "under policy evaluation the policy's values do not converge (%1 after %2 sweeps): from some "
                   "state it never reaches a terminal, while the optimal policy does")
            .arg(QLatin1String(core::stopReasonName(own.stop)))
            .arg(own.sweeps);
    for (core::StateId s = 0; s < w.stateCount(); ++s) {
        const size_t i = static_cast<size_t>(s);
        if (w.cells[i] == core::CellKind::Wall) continue;
        if (!(own.values[i] >= optimal.values[i] - t.tolerance))
            return Text::tr("the policy is worth %1 in %2 under policy evaluation; the optimal value is %3")
                .arg(num(own.values[i]), cell(w, s), num(optimal.values[i]));
    }
    return QString();
}

QString checkPath(const GradingTest& t, const PlanReport* optimal, const RunResult& r) {
    const World& w = t.world.world;
    const core::GridWorld view = w.view();
    const double gamma = t.gamma ? *t.gamma : 1.0;
    core::StateId s = w.start;
    double total = 0, discount = 1;
    QStringList path{cell(w, s)};
    // The greedy path is deterministic (the first listed action, the intended move), so a state met twice is a loop.
    std::vector<bool> seen(static_cast<size_t>(w.stateCount()), false);
    while (!core::isTerminal(view, s)) {
        if (seen[static_cast<size_t>(s)])
            return Text::tr("the greedy path from the start goes round in a loop: %1").arg(path.join(QLatin1Char(' ')));
        seen[static_cast<size_t>(s)] = true;
        const int a = core::firstAction(static_cast<core::ActionMask>(r.policy[static_cast<size_t>(s)]) &
                                        core::availableActions(view, s));
        if (a < 0) return Text::tr("the greedy path from the start ends in %1 without an action").arg(cell(w, s));
        const core::Outcome o = core::intendedOutcome(view, s, a);
        total += discount * o.reward;
        discount *= gamma;
        s = o.next;
        path << QLatin1String(core::actionName(a)) << cell(w, s);
    }
    const QString got =
        Text::tr("the greedy path from the start returns %1 in %2 steps").arg(num(total)).arg(path.size() / 2);
    if (optimal && total < optimal->values[static_cast<size_t>(w.start)] - t.tolerance)
        return got + Text::tr("; the optimal return is %1").arg(num(optimal->values[static_cast<size_t>(w.start)]));
    if (t.minReturn && total < *t.minReturn - t.tolerance)
        return got + Text::tr("; expected at least %1").arg(num(*t.minReturn));
    if (t.maxReturn && total > *t.maxReturn + t.tolerance)
        return got + Text::tr("; expected at most %1").arg(num(*t.maxReturn));
    return QString();
}

QString checkCycle(const GradingTest& t, double threshold, const RunResult& r) {
    const World& w = t.world.world;
    std::vector<core::ActionMask> policy(r.policy.begin(), r.policy.end());
    const CycleReport c = cycleOf(w, policy.data(), w.start);
    if (!c.cycle.found) return Text::tr("the greedy policy has no cycle from the start");
    if (c.cycle.averageReward < threshold - t.tolerance)
        return Text::tr("the greedy cycle (%1 steps) averages %2 reward a step; expected at least %3")
            .arg(c.cycle.length)
            .arg(num(c.cycle.averageReward), num(threshold));
    return QString();
}

QString checkSame(const World& w, const RunResult& a, const RunResult& b) {
    if (a.actionsDigest != b.actionsDigest || a.steps != b.steps)
        return Text::tr("the two runs took different actions");
    for (size_t i = 0; i < a.values.size() && i < b.values.size(); ++i)
        if (!(a.values[i] == b.values[i]) && !(std::isnan(a.values[i]) && std::isnan(b.values[i])))
            return Text::tr("the two runs end with different values: V%1 = %2 and %3")
                .arg(cell(w, static_cast<core::StateId>(i)), num(a.values[i]), num(b.values[i]));
    if (a.policy != b.policy || a.q.size() != b.q.size()) return Text::tr("the two runs end with different policies");
    for (size_t i = 0; i < a.q.size(); ++i)
        if (!(a.q[i] == b.q[i]) && !(std::isnan(a.q[i]) && std::isnan(b.q[i])))
            return Text::tr("the two runs end with different Q values");
    return QString();
}

}  // namespace

std::vector<RunRequest> runRequests(const GradingTest& test) {
    std::vector<RunRequest> runs;
    for (uint32_t seed : test.seeds) {
        runs.push_back({seed, test.steps, test.episodes});
        if (test.check == CheckKind::Determinism) runs.push_back({seed, test.steps, test.episodes});
    }
    return runs;
}

Verdict judge(const GradingTest& test, const std::vector<RunResult>& runs) {
    return judge(test, runs, referenceOf(test));
}

Verdict judge(const GradingTest& test, const std::vector<RunResult>& runs, const Reference& reference) {
    const World& w = test.world.world;
    Verdict verdict;
    if (!reference.problem.isEmpty()) {
        // The grade command refuses such an assignment before grading (referenceProblem()); never grade against it.
        verdict.reason = reference.problem;
        verdict.seed = test.seeds.front();
        return verdict;
    }
    const PlanReport& expected = reference.optimal;
    const double cycleThreshold =
        test.optimalCycle ? expected.cycle.cycle.averageReward : test.minAverageReward.value_or(0);

    const int per = test.check == CheckKind::Determinism ? 2 : 1;
    const int needed = test.minPassing > 0 ? test.minPassing : static_cast<int>(test.seeds.size());
    int passed = 0;
    for (size_t k = 0; k < test.seeds.size(); ++k) {
        const RunResult& r = runs[k * per];
        QString why = r.failure;
        if (why.isEmpty()) why = shapeProblem(w, r);
        if (why.isEmpty() && per == 2) {
            why = runs[k * per + 1].failure;
            if (why.isEmpty()) why = shapeProblem(w, runs[k * per + 1]);
            if (why.isEmpty()) why = checkSame(w, r, runs[k * per + 1]);
        }
        if (why.isEmpty()) {
            switch (test.check) {
            case CheckKind::Values: why = checkValues(test, reference.values, r); break;
            case CheckKind::Policy: why = checkPolicy(test, expected, r); break;
            case CheckKind::Determinism: break;
            case CheckKind::Learning: why = checkPath(test, test.optimalPath ? &expected : nullptr, r); break;
            case CheckKind::Cycle: why = checkCycle(test, cycleThreshold, r); break;
            }
        }
        if (why.isEmpty()) {
            ++passed;
        } else if (verdict.reason.isEmpty()) {
            verdict.reason = why;
            verdict.seed = test.seeds[k];
        }
    }
    verdict.passed = passed >= needed;
    if (verdict.passed) {
        verdict.reason.clear();
        verdict.seed = 0;
    } else if (test.seeds.size() > 1) {
        verdict.reason = Text::tr("%1 of %2 seeds passed, %3 needed; seed %4: %5")
                             .arg(passed)
                             .arg(test.seeds.size())
                             .arg(needed)
                             .arg(verdict.seed)
                             .arg(verdict.reason);
    }
    return verdict;
}

}  // namespace crawlerlab::grading

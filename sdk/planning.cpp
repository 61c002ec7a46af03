// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/planning.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sdk/number_text.h"

namespace crawlerlab {

using namespace core;

namespace {

struct Refinement {
    int sweeps = 0;
    double residual = 0, span = 0;
    bool converged = false;
};

// At γ = 1 float sweeps can settle far from the fixed point: a chain that takes T steps to end amplifies the
// rounding of each backup (half an ulp, 0.002 at |V| = 65 000) up to T times, so the cliff's random walk
// (T = 65 375) rests 16 away from its true value. The same backups in double precision, from where the float
// sweeps stopped, take the values the rest of the way: until the residual is at most θ (or at double
// precision), within `budget` sweeps.
Refinement refineInDouble(const GridWorld& w, const PlannerOptions& o, std::vector<Value>& values, int budget) {
    const StateId n = stateCount(w);
    std::vector<double> v(values.begin(), values.end()), next(v.size());
    const bool inPlace = o.mode == SweepMode::InPlace;
    Refinement r;
    double best = 0;
    int sinceImprovement = 0;
    while (r.sweeps < budget) {
        double residual = 0, lowest = 0, highest = 0, largest = 0;
        bool first = true;
        std::vector<double>& to = inPlace ? v : next;
        for (StateId s = 0; s < n; ++s) {
            if (isWall(w, s)) {
                to[s] = 0;
                continue;
            }
            ActionMask actions = availableActions(w, s);
            if (o.backup == Backup::GivenPolicy) actions &= o.policy[s];
            double value = 0, sum = 0;
            bool any = false;
            for (int a = 0; a < kActionCount; ++a) {
                if (!hasAction(actions, a)) continue;
                Outcome out[kMaxOutcomes];
                const int count = transitionOutcomes(w, s, a, out);
                double q = 0;
                for (int i = 0; i < count; ++i)
                    q += double(out[i].probability) * (double(out[i].reward) + double(o.gamma) * v[out[i].next]);
                if (!any || q > value) value = q;
                sum += q;
                any = true;
            }
            if (any && o.backup != Backup::Optimal) value = sum / actionCount(actions);
            const double d = value - v[s];
            lowest = first ? d : std::min(lowest, d);
            highest = first ? d : std::max(highest, d);
            first = false;
            residual = std::max(residual, std::fabs(d));
            largest = std::max(largest, std::fabs(value));
            to[s] = value;
        }
        if (!inPlace) v.swap(next);
        ++r.sweeps;
        r.residual = residual;
        r.span = highest - lowest;
        if (residual <= o.theta) {
            r.converged = true;
            break;
        }
        if (r.sweeps == 1 || residual < best * 0.999) {
            best = residual;
            sinceImprovement = 0;
        } else if (++sinceImprovement >= ValueIterationPlanner::kStallSweeps &&
                   residual <= 16 * std::numeric_limits<double>::epsilon() * std::max(1.0, largest)) {
            r.converged = true;
            break;
        }
    }
    for (StateId s = 0; s < n; ++s) values[s] = static_cast<Value>(v[s]);
    return r;
}

}  // namespace

PlanReport planWorld(const World& world, const PlannerOptions& options) {
    const GridWorld view = world.view();
    PlanReport report;
    std::vector<Value> first(world.stateCount(), 0), second(world.stateCount(), 0);
    std::vector<uint8_t> marks(world.stateCount(), 0);
    ValueIterationPlanner planner(view, options, first.data(), second.data(), marks.data());
    report.stop = planner.run();
    report.sweeps = planner.sweeps();
    report.residual = planner.residual();
    report.span = planner.span();
    report.divergence = planner.divergence();
    report.values.assign(planner.values(), planner.values() + world.stateCount());
    if (options.gamma >= 1 && report.stop == StopReason::Converged) {
        const Refinement r =
            refineInDouble(view, options, report.values, std::max(1, options.maxSweeps - report.sweeps));
        report.sweeps += r.sweeps;
        report.residual = static_cast<Value>(r.residual);
        report.span = static_cast<Value>(r.span);
        report.stop = r.converged ? StopReason::Converged : StopReason::MaxSweeps;
    }
    report.policy.resize(world.stateCount());
    if (options.backup == Backup::Optimal) {
        greedyPolicy(view, report.values.data(), options.gamma, report.policy.data());
    } else {
        // An evaluated policy is the policy itself: the given masks, or every available action.
        for (StateId s = 0; s < world.stateCount(); ++s) {
            const ActionMask available = availableActions(view, s);
            report.policy[s] = options.backup == Backup::GivenPolicy ? (options.policy[s] & available) : available;
        }
    }
    report.cycle = cycleOf(world, report.policy.data(), world.start);
    return report;
}

CycleReport cycleOf(const World& world, const ActionMask* policy, StateId from) {
    std::vector<StateId> next(world.stateCount() * kActionCount);
    std::vector<Value> reward(next.size());
    buildDeterministicModel(world.view(), next.data(), reward.data());
    const DeterministicModel model = {world.stateCount(), next.data(), reward.data()};
    CycleReport report;
    report.cycle = findPolicyCycle(model, policy, from);
    if (report.cycle.found) {
        report.states.resize(report.cycle.length);
        std::vector<uint8_t> actions(report.cycle.length);
        listPolicyCycle(model, policy, report.cycle, report.states.data(), actions.data(), report.cycle.length);
        report.actions.assign(actions.begin(), actions.end());
    }
    return report;
}

// JSON has no NaN or infinity: a diverged value is null rather than an invalid document. A value is a float and
// goes out as the shortest decimal that reads back to it (jsonNumber, sdk/number_text.h).
QJsonObject policyJson(const World& world, const Value* values, const ActionMask* policy, const CycleReport& cycle) {
    QJsonArray valueRows, policyRows, tieRows;
    for (int r = 0; r < world.rows; ++r) {
        QJsonArray valueRow, policyRow, tieRow;
        for (int c = 0; c < world.cols; ++c) {
            const StateId s = world.stateAt(r, c);
            const bool wall = world.cells[s] == CellKind::Wall;
            valueRow.append(wall ? QJsonValue() : jsonNumber(values[s]));
            const int first = firstAction(policy[s]);
            policyRow.append(first < 0 ? QJsonValue() : QJsonValue(QString::fromLatin1(actionName(first))));
            QJsonArray ties;
            for (int a = 0; a < kActionCount; ++a)
                if (hasAction(policy[s], a)) ties.append(QString::fromLatin1(actionName(a)));
            tieRow.append(ties);
        }
        valueRows.append(valueRow);
        policyRows.append(policyRow);
        tieRows.append(tieRow);
    }
    QJsonObject out;
    out["values"] = valueRows;
    out["policy"] = policyRows;
    out["ties"] = tieRows;
    if (cycle.cycle.found) {
        QJsonArray states, actions;
        for (StateId s : cycle.states) states.append(QJsonArray{s / world.cols, s % world.cols});
        for (int a : cycle.actions) actions.append(QString::fromLatin1(actionName(a)));
        QJsonObject c;
        c["states"] = states;
        c["actions"] = actions;
        c["length"] = cycle.cycle.length;
        c["lead_in"] = cycle.cycle.leadIn;
        c["total_reward"] = jsonNumber(cycle.cycle.totalReward);
        c["average_reward"] = jsonNumber(cycle.cycle.averageReward);
        out["cycle"] = c;
    } else {
        out["cycle"] = QJsonValue();
    }
    return out;
}

QJsonObject planJson(const World& world, const PlanReport& report) {
    QJsonObject out = policyJson(world, report.values.data(), report.policy.data(), report.cycle);
    out["sweeps"] = report.sweeps;
    out["residual"] = jsonNumber(report.residual);
    out["span"] = jsonNumber(report.span);
    out["stop"] = QString::fromLatin1(stopReasonName(report.stop));
    return out;
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `solve` (value iteration as a planner) and `evaluate` (policy evaluation).
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include "arguments.h"
#include "commands.h"
#include "world_text.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
const QSet<QString> kPlanOptions = {"gamma", "sweep", "theta", "max-sweeps", "policy"};

PlannerOptions plannerOptions(const Arguments& a) {
    PlannerOptions o;
    o.gamma = static_cast<Value>(a.number("gamma", 0.9, 1e-9, 1));
    const QString sweep = a.text("sweep", "sync");
    if (sweep != "sync" && sweep != "inplace")
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "--sweep: expected sync or inplace, got \"%1\"").arg(sweep));
    o.mode = sweep == "inplace" ? SweepMode::InPlace : SweepMode::Synchronous;
    o.theta = static_cast<Value>(a.number("theta", 1e-4, 0, 1e6));
    o.maxSweeps = static_cast<int32_t>(a.integer("max-sweeps", 100000, 1, 100000000));
    return o;
}

// Reads a policy written by `solve --json` (or by hand): {"policy": rows x cols of action names or null}.
std::vector<ActionMask> readPolicy(const QString& path, const World& world) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(path, file.errorString()));
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (doc.isNull())
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(path, parseError.errorString()));
    const QJsonArray rows = doc.object().value("policy").toArray();
    if (rows.size() != world.rows)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: policy: expected %2 rows, got %3")
                             .arg(path)
                             .arg(world.rows)
                             .arg(rows.size()));
    std::vector<ActionMask> policy(world.stateCount(), 0);
    for (int r = 0; r < world.rows; ++r) {
        const QJsonArray row = rows[r].toArray();
        if (row.size() != world.cols)
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: policy[%2]: expected %3 columns")
                                 .arg(path)
                                 .arg(r)
                                 .arg(world.cols));
        for (int c = 0; c < world.cols; ++c) {
            if (row[c].isNull()) continue;
            const int a = actionFromName(row[c].toString().toLatin1().constData());
            if (a < 0)
                throw UsageError(QCoreApplication::translate(
                                     "CrawlerLabCli", "%1: policy[%2][%3]: expected up, down, left, right or null")
                                     .arg(path)
                                     .arg(r)
                                     .arg(c));
            policy[world.stateAt(r, c)] = actionBit(a);
        }
    }
    return policy;
}

int plan(const QStringList& args, bool evaluate) {
    const Arguments a(args, kPlanOptions, {"json"});
    if (a.positional().size() != 1)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "expected exactly one WORLD (a file or preset:NAME)"));
    if (!evaluate && a.has("policy"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--policy belongs to evaluate"));
    const World world = loadWorldOrThrow(a.positional()[0]);
    PlannerOptions o = plannerOptions(a);
    std::vector<ActionMask> given;
    if (evaluate) {
        const QString policy = a.text("policy", "random");
        if (policy == "random") {
            o.backup = Backup::RandomPolicy;
        } else {
            given = readPolicy(policy, world);
            o.backup = Backup::GivenPolicy;
            o.policy = given.data();
        }
    }
    const PlanReport report = planWorld(world, o);
    if (a.has("json")) {
        out(QString::fromUtf8(QJsonDocument(planJson(world, report)).toJson(QJsonDocument::Compact)) + "\n");
    } else {
        out(QString("%1: %2 after %3 sweeps (gamma %4, %5), residual %6\n")
                .arg(world.name.isEmpty() ? a.positional()[0] : world.name)
                .arg(stopReasonName(report.stop))
                .arg(report.sweeps)
                .arg(o.gamma)
                .arg(sweepModeName(o.mode))
                .arg(report.residual, 0, 'g', 3));
        out(valueTableText(world, report.values.data(), report.policy.data()));
        out("cycle from the start: " + cycleText(world, report.cycle) + "\n");
    }
    // Diverging is a result, not a failure of the program, but scripts may want to notice it.
    return report.stop == StopReason::Diverging ? 3 : 0;
}
}  // namespace

int solveCommand(const QStringList& args) {
    return plan(args, false);
}

int evaluateCommand(const QStringList& args) {
    return plan(args, true);
}

}  // namespace crawlerlab::cli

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
#include "sdk/input_file.h"
#include "sdk/json_duplicate_keys.h"
#include "terminal_text.h"
#include "world_text.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
const QSet<QString> kPlanOptions = {"gamma", "sweep", "theta", "max-sweeps", "policy"};

PlannerOptions plannerOptions(const Arguments& a) {
    PlannerOptions o;
    // γ = 0 is as learn takes it: V(s) is the best immediate reward.
    o.gamma = static_cast<Value>(a.number("gamma", 0.9, 0, 1));
    const QString sweep = a.text("sweep", "sync");
    if (sweep != "sync" && sweep != "inplace")
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "--sweep: expected sync or inplace, got \"%1\"").arg(sweep));
    o.mode = sweep == "inplace" ? SweepMode::InPlace : SweepMode::Synchronous;
    o.theta = static_cast<Value>(a.number("theta", 1e-4, 0, 1e6));
    o.maxSweeps = static_cast<int32_t>(a.integer("max-sweeps", 100000, 1, 100000000));
    return o;
}

// A policy file is rows x cols of short names: 64 MB is more than a 1024 x 1024 world's.
const qint64 kMaxPolicySize = 64 * 1024 * 1024;

QString availableText(ActionMask mask) {
    QStringList names;
    for (int a = 0; a < kActionCount; ++a)
        if (hasAction(mask, a)) names << QString::fromLatin1(actionName(a));
    return names.isEmpty() ? QCoreApplication::translate("CrawlerLabCli", "none") : names.join(", ");
}

// Reads a policy written by `solve --json` (or by hand): {"policy": rows x cols of action names or null}. Every
// cell names one of its available actions, or null where it has none: a policy that takes an action a cell does
// not have, or none where it has some, is not a policy of this world.
std::vector<ActionMask> readPolicy(const QString& file, const World& world) {
    // `-` is standard input, named as the world read from it is named.
    const QString path = file == QLatin1String("-") ? QStringLiteral("stdin") : file;
    const auto fail = [&](const QString& where, const QString& what) {
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2: %3").arg(path, where, what));
    };
    QString reason;
    const std::optional<QByteArray> text = readInput(file, kMaxPolicySize, &reason);
    if (!text) throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(path, reason));
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(*text, &parseError);
    if (doc.isNull())
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(path, parseError.errorString()));
    if (const QString repeated = firstDuplicateKey(*text); !repeated.isEmpty())
        fail(repeated, QCoreApplication::translate("CrawlerLabCli", "the key appears twice"));
    const QJsonArray rows = doc.object().value("policy").toArray();
    if (rows.size() != world.rows)
        fail("policy",
             QCoreApplication::translate("CrawlerLabCli", "expected %1 rows, got %2").arg(world.rows).arg(rows.size()));
    const GridWorld view = world.view();
    std::vector<ActionMask> policy(world.stateCount(), 0);
    for (int r = 0; r < world.rows; ++r) {
        const QJsonArray row = rows[r].toArray();
        if (row.size() != world.cols)
            fail(QString("policy[%1]").arg(r),
                 QCoreApplication::translate("CrawlerLabCli", "expected %1 columns").arg(world.cols));
        for (int c = 0; c < world.cols; ++c) {
            const QString cell = QString("policy[%1][%2]").arg(r).arg(c);
            const StateId s = world.stateAt(r, c);
            const ActionMask available = availableActions(view, s);
            if (row[c].isNull()) {
                if (available != 0)
                    fail(cell, QCoreApplication::translate("CrawlerLabCli",
                                                           "null, but cell (%1,%2) has actions (%3): name one")
                                   .arg(r)
                                   .arg(c)
                                   .arg(availableText(available)));
                continue;
            }
            const int a = row[c].isString() ? actionFromName(row[c].toString().toLatin1().constData()) : -1;
            if (a < 0)
                fail(cell, QCoreApplication::translate("CrawlerLabCli", "expected up, down, left, right or null"));
            if (!hasAction(available, a))
                fail(cell,
                     QCoreApplication::translate("CrawlerLabCli", "%1 is not available in cell (%2,%3) (available: %4)")
                         .arg(QString::fromLatin1(actionName(a)))
                         .arg(r)
                         .arg(c)
                         .arg(availableText(available)));
            policy[s] = actionBit(a);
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
    if (a.positional()[0] == QLatin1String("-") && a.text("policy") == QLatin1String("-"))
        throw UsageError(QCoreApplication::translate(
            "CrawlerLabCli", "the WORLD and --policy cannot both be - (standard input holds one file)"));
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
                .arg(displayText(world.name.isEmpty() ? a.positional()[0] : world.name))
                .arg(stopReasonName(report.stop))
                .arg(report.sweeps)
                .arg(o.gamma)
                .arg(sweepModeName(o.mode))
                .arg(report.residual, 0, 'g', 3));
        out(valueTableText(world, report.values.data(), report.policy.data()));
        // Past the float range the values are infinite: their greedy path would be one of ties, not a result.
        out("cycle from the start: " +
            (report.stop == StopReason::Overflow ? QStringLiteral("none, the values are not finite numbers")
                                                 : cycleText(world, report.cycle)) +
            "\n");
    }
    // Diverging is a result, not a failure of the program, but scripts may want to notice it. Values past the
    // float range are no result at all: the world's rewards are too large for the program.
    if (report.stop == StopReason::Overflow) {
        err(QCoreApplication::translate("CrawlerLabCli",
                                        "crawlerlab-cli: the values left the float range (±3.4e38) after sweep %1: "
                                        "scale the rewards down\n")
                .arg(report.sweeps));
        return 1;
    }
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

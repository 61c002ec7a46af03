// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/experiment/experiment_export.h"

#include <QIODevice>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include "sdk/atomic_save.h"
#include "sdk/number_text.h"
#include "sdk/planning.h"
#include "sdk/runner/step_log_csv.h"

namespace crawlerlab {

namespace {

// Written into memory first and then atomically (sdk/atomic_save.h): a failed export never leaves half a file.
bool writeFile(const QString& path, QString* error, const std::function<void(QTextStream&)>& body) {
    QByteArray text;
    QTextStream out(&text, QIODevice::WriteOnly);
    body(out);
    out.flush();
    QString reason;
    if (!writeFileAtomically(path, text, &reason)) {
        if (error) *error = path + QStringLiteral(": ") + reason;
        return false;
    }
    return true;
}

QString actionsText(core::ActionMask mask) {
    QStringList names;
    for (int a = 0; a < core::kActionCount; ++a)
        if (core::hasAction(mask, a)) names << QString::fromLatin1(core::actionName(a));
    return names.join('|');
}

}  // namespace

namespace {
// Every run's rows of one kind, behind the run's value and seed (docs/step-log.md).
bool writeRunLogs(const ExperimentResults& results, LogRows rows, const QString& path, QString* error) {
    StepLogCsv csv(rows, {QStringLiteral("value"), QStringLiteral("seed")});
    for (const RunResult& r : results.runs)
        csv.add(r.log, r.cols, {results.spec.valueLabel(r.valueIndex), QString::number(r.seed)});
    return csv.save(path, error);
}
}  // namespace

bool writeStepMetricsCsv(const ExperimentResults& results, const QString& path, QString* error) {
    return writeRunLogs(results, LogRows::Steps, path, error);
}

bool writeEpisodeMetricsCsv(const ExperimentResults& results, const QString& path, QString* error) {
    return writeRunLogs(results, LogRows::Episodes, path, error);
}

bool writeCyclesCsv(const ExperimentResults& results, const QString& path, QString* error) {
    return writeFile(path, error, [&](QTextStream& out) {
        out << "value,seed,step,cycle_average,cycle_length\n";
        for (const RunResult& r : results.runs) {
            const QString label = csvField(results.spec.valueLabel(r.valueIndex));
            for (size_t c = 0; c < r.cycleSteps.size(); ++c)
                out << label << ',' << r.seed << ',' << r.cycleSteps[c] << ',' << r.cycleAverages[c] << ','
                    << r.cycleLengths[c] << '\n';
        }
    });
}

bool writeCurvesCsv(const ExperimentResults& results, const QString& path, QString* error) {
    return writeFile(path, error, [&](QTextStream& out) {
        out << "value,series,step,mean,lower,upper\n";
        for (const ValueSummary& v : results.values) {
            for (const auto& [name, band] : {std::pair<const char*, const Band*>{"moving_average", &v.movingAverage},
                                             {"cycle_average", &v.cycleAverage}})
                for (size_t i = 0; i < band->steps.size(); ++i)
                    out << csvField(v.label) << ',' << name << ',' << band->steps[i] << ',' << band->mean[i] << ','
                        << band->lower[i] << ',' << band->upper[i] << '\n';
        }
    });
}

bool writeSummaryCsv(const ExperimentResults& results, const QString& path, QString* error) {
    return writeFile(path, error, [&](QTextStream& out) {
        out << csvField(results.spec.sweepKey.isEmpty() ? QStringLiteral("algorithm") : results.spec.sweepKey)
            << ",runs,optimal_average,median_steps_to_optimal,reached_optimal,median_steps_to_final,"
               "final_average_mean,final_average_lower,final_average_upper,final_moving_average\n";
        for (const ValueSummary& v : results.values) {
            // A value whose every run stopped has no figures: empty cells, not zeros that read as results.
            if (v.runs == 0) {
                out << csvField(v.label) << ",0,,,,,,,,\n";
                continue;
            }
            out << csvField(v.label) << ',' << v.runs << ',' << v.optimalAverage << ',' << v.medianStepsToOptimal << ','
                << v.reachedShare << ',' << v.medianStepsToFinal << ',' << v.finalMean << ',' << v.finalLower << ','
                << v.finalUpper << ',' << v.finalMovingMean << '\n';
        }
    });
}

QJsonObject summaryJson(const ExperimentResults& results) {
    const ExperimentSpec& spec = results.spec;
    QJsonArray seeds, values;
    for (uint32_t s : spec.seeds) seeds.append(static_cast<qint64>(s));
    for (const ValueSummary& v : results.values) {
        // The optimal gait's average is a float's (planWorld's cycle), kept in a double: printed as that float.
        QJsonObject o{{"value", v.label},
                      {"runs", v.runs},
                      {"optimal_average", jsonNumber(static_cast<core::Value>(v.optimalAverage))}};
        // Only the metrics the experiment file asked for.
        if (spec.metrics.contains("steps_to_optimal"))
            o["median_steps_to_optimal"] =
                v.medianStepsToOptimal < 0 ? QJsonValue() : QJsonValue(v.medianStepsToOptimal);
        if (spec.metrics.contains("reached_optimal")) o["reached_optimal"] = v.reachedShare;
        if (spec.metrics.contains("steps_to_final")) o["median_steps_to_final"] = v.medianStepsToFinal;
        if (spec.metrics.contains("final_average_reward"))
            o["final_average_reward"] =
                QJsonObject{{"mean", v.finalMean}, {"lower", v.finalLower}, {"upper", v.finalUpper}};
        if (spec.metrics.contains("final_moving_average")) o["final_moving_average"] = v.finalMovingMean;
        values.append(o);
    }
    return {{"name", spec.name},
            {"environment", QJsonObject{{"plugin", spec.environment},
                                        {"parameters", QJsonObject::fromVariantMap(spec.environmentParameters)}}},
            {"algorithm", QJsonObject{{"plugin", spec.algorithm},
                                      {"parameters", QJsonObject::fromVariantMap(spec.algorithmParameters)}}},
            {"steps", spec.steps},
            {"episodes", spec.episodes},
            {"seeds", seeds},
            {"sweep", spec.sweepKey.isEmpty() ? QJsonValue() : QJsonValue(spec.sweepKey)},
            {"cancelled", results.cancelled},
            {"seconds", results.seconds},
            {"values", values}};
}

bool writeSummaryJson(const ExperimentResults& results, const QString& path, QString* error) {
    return writeFile(path, error, [&](QTextStream& out) { out << QJsonDocument(summaryJson(results)).toJson(); });
}

QString summaryTable(const ExperimentResults& results) {
    const QString key = results.spec.sweepKey.isEmpty() ? QStringLiteral("algorithm") : results.spec.sweepKey;
    QString text = QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                       .arg(key, -12)
                       .arg(QStringLiteral("optimal"), 8)
                       .arg(QStringLiteral("reached"), 8)
                       .arg(QStringLiteral("median steps"), 12)
                       .arg(QStringLiteral("settled at"), 10)
                       .arg(QStringLiteral("final average (95% CI)"));
    for (const ValueSummary& v : results.values) {
        // A value whose runs all stopped has no numbers: a row of zeros would read like a result.
        if (v.runs == 0) {
            text += QStringLiteral("%1  %2  every run stopped\n").arg(v.label, -12).arg(v.optimalAverage, 8, 'f', 4);
            continue;
        }
        text += QStringLiteral("%1  %2  %3  %4  %5  %6 [%7, %8]\n")
                    .arg(v.label, -12)
                    .arg(v.optimalAverage, 8, 'f', 4)
                    .arg(QStringLiteral("%1%").arg(qRound(v.reachedShare * 100)), 8)
                    .arg(v.medianStepsToOptimal < 0 ? QStringLiteral("-") : QString::number(v.medianStepsToOptimal), 12)
                    .arg(v.medianStepsToFinal, 10)
                    .arg(v.finalMean, 0, 'f', 4)
                    .arg(v.finalLower, 0, 'f', 4)
                    .arg(v.finalUpper, 0, 'f', 4);
    }
    return text;
}

QJsonObject snapshotJson(const World& world, const AgentSnapshot& snapshot) {
    const CycleReport cycle = cycleOf(world, snapshot.policy.data(), world.start);
    QJsonObject o = policyJson(world, snapshot.values.data(), snapshot.policy.data(), cycle);
    if (snapshot.q.size() != static_cast<size_t>(world.stateCount() * core::kActionCount)) {
        o["q"] = QJsonValue();
        return o;
    }
    QJsonArray rows;
    for (int r = 0; r < world.rows; ++r) {
        QJsonArray cols;
        for (int c = 0; c < world.cols; ++c) {
            QJsonArray q;
            for (int a = 0; a < core::kActionCount; ++a)
                q.append(jsonNumber(snapshot.q[world.stateAt(r, c) * core::kActionCount + a]));
            cols.append(q);
        }
        rows.append(cols);
    }
    o["q"] = rows;
    o["steps"] = snapshot.steps;
    return o;
}

bool writeSnapshotJson(const World& world, const AgentSnapshot& snapshot, const QString& path, QString* error) {
    return writeFile(path, error,
                     [&](QTextStream& out) { out << QJsonDocument(snapshotJson(world, snapshot)).toJson(); });
}

bool writeSnapshotCsv(const World& world, const AgentSnapshot& snapshot, const QString& path, QString* error) {
    return writeFile(path, error, [&](QTextStream& out) {
        out << "row,col,value,policy,ties,q_up,q_down,q_left,q_right\n";
        const bool hasQ = snapshot.q.size() == static_cast<size_t>(world.stateCount() * core::kActionCount);
        for (core::StateId s = 0; s < world.stateCount(); ++s) {
            const core::ActionMask mask = static_cast<size_t>(s) < snapshot.policy.size() ? snapshot.policy[s] : 0;
            out << s / world.cols << ',' << s % world.cols << ','
                << (static_cast<size_t>(s) < snapshot.values.size() ? snapshot.values[s] : 0) << ','
                << (mask ? core::actionName(core::firstAction(mask)) : "") << ',' << actionsText(mask);
            for (int a = 0; a < core::kActionCount; ++a) {
                out << ',';
                if (hasQ) out << snapshot.q[s * core::kActionCount + a];
            }
            out << '\n';
        }
    });
}

}  // namespace crawlerlab

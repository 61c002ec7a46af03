// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/charts/experiment_report.h"

#include <QChart>
#include <QDir>
#include <memory>

#include "app/charts/chart_export.h"
#include "app/charts/experiment_charts.h"
#include "app/experiment/experiment_export.h"
#include "sdk/atomic_save.h"
#include "sdk/plugin/plugin_factory.h"
#include "sdk/plugin/registry.h"

namespace crawlerlab {

namespace {
// A value's label as a file name inside the output folder: the labels are the experiment file's own text, and
// "../../x" or "/tmp/x" wrote outside it. Letters, digits, '.', '-', '_' and '+' stay; anything else (a
// separator, a control character) becomes '_', and leading dots go. A label that had to change gets the value's
// number, so that two such labels never share a file.
QString fileStemOf(const QString& label, int value) {
    QString stem;
    for (const QChar c : label)
        stem += c.isLetterOrNumber() || c == QLatin1Char('.') || c == QLatin1Char('-') || c == QLatin1Char('_') ||
                        c == QLatin1Char('+')
                    ? c
                    : QLatin1Char('_');
    while (stem.startsWith(QLatin1Char('.'))) stem.remove(0, 1);
    if (stem == label && !stem.isEmpty()) return stem;
    return QStringLiteral("%1value%2").arg(stem.isEmpty() ? QString() : stem + QLatin1Char('-')).arg(value + 1);
}

// The learned policies of the first seed of every value: what a report shows next to the charts.
bool writePolicies(const ExperimentResults& results, const PluginRegistry& registry, const QDir& dir, QString* error) {
    if (!makeFolder(dir.filePath(QStringLiteral("policies")), error)) return false;
    const size_t seeds = results.spec.seeds.size();
    for (int v = 0; v < results.spec.valueCount(); ++v) {
        const RunResult& run = results.runs[v * seeds];
        if (!run.failure.isEmpty() || run.finalSnapshot.policy.empty()) continue;
        // Each value's own environment: an environment sweep changes the grid.
        EnvironmentPlugin* plugin = registry.environmentPlugin(results.spec.environmentFor(v));
        QString ignored;
        // Through the guarded factory, as the runs were made: a plugin that throws here is skipped, not fatal.
        const std::unique_ptr<Environment> env =
            plugin ? createEnvironment(*plugin, results.spec.environmentFor(v),
                                       results.spec.environmentParametersFor(v), run.seed, &ignored)
                   : nullptr;
        if (!env || !env->model()) continue;
        const QString base = dir.filePath(
            QStringLiteral("policies/%1-seed%2").arg(fileStemOf(results.spec.valueLabel(v), v)).arg(run.seed));
        if (!writeSnapshotJson(*env->model(), run.finalSnapshot, base + QStringLiteral(".json"), error) ||
            !writeSnapshotCsv(*env->model(), run.finalSnapshot, base + QStringLiteral(".csv"), error))
            return false;
    }
    return true;
}

bool writeCharts(const ExperimentResults& results, const QDir& dir, const QSize& size, QString* error) {
    const std::pair<QString, std::unique_ptr<QChart>> exported[] = {
        {QStringLiteral("learning-curve"),
         std::unique_ptr<QChart>(charts::learningCurveChart(results, charts::Curve::MovingAverage))},
        {QStringLiteral("gait-curve"),
         std::unique_ptr<QChart>(charts::learningCurveChart(results, charts::Curve::CycleAverage))},
        {QStringLiteral("summary"), std::unique_ptr<QChart>(charts::summaryBarChart(results))}};
    for (const auto& [name, chart] : exported)
        for (const char* suffix : {".png", ".svg", ".pdf"})
            if (!charts::exportChart(chart.get(), dir.filePath(name + QLatin1String(suffix)), size, error))
                return false;
    return true;
}
}  // namespace

bool writeExperimentReport(const ExperimentResults& results, const PluginRegistry& registry, const QString& directory,
                           const QSize& chartSize, QString* error) {
    if (!makeFolder(directory, error)) return false;
    const QDir dir(directory);
    const auto file = [&](const char* name) { return dir.filePath(QLatin1String(name)); };
    return writeStepMetricsCsv(results, file("steps.csv"), error) &&
           writeEpisodeMetricsCsv(results, file("episodes.csv"), error) &&
           writeCyclesCsv(results, file("cycles.csv"), error) && writeCurvesCsv(results, file("curves.csv"), error) &&
           writeSummaryCsv(results, file("summary.csv"), error) &&
           writeSummaryJson(results, file("summary.json"), error) && writePolicies(results, registry, dir, error) &&
           writeCharts(results, dir, chartSize, error);
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `experiment FILE --out DIR`: runs an experiment file over its seeds and values on every core and writes
// what a report needs into DIR: the metrics and summary as CSV and JSON, the charts as PNG, SVG and PDF,
// and each value's learned policy with V and Q. Prints a progress line and the summary table.
#include <QCoreApplication>
#include <QDir>
#include <csignal>

#include "app/charts/experiment_report.h"
#include "app/experiment/experiment_export.h"
#include "app/experiment/experiment_runner.h"
#include "arguments.h"
#include "commands.h"
#include "plugin_setup.h"
#include "sdk/atomic_save.h"
#include "sdk/number_text.h"
#include "terminal_text.h"

namespace crawlerlab::cli {

namespace {

const QSet<QString> kExperimentOptions = {"out", "threads", "size"};

ExperimentRunner* interrupted = nullptr;
// Ctrl-C stops after the runs under way, and what finished is still written out.
extern "C" void onInterrupt(int) {
    if (interrupted) interrupted->cancel();
}

QSize chartSize(const Arguments& a) {
    const QStringList wh = a.text("size", "1000x600").split('x');
    long long w = 0, h = 0;
    const bool okW = readWholeNumber(wh.value(0), &w), okH = readWholeNumber(wh.value(1), &h);
    if (wh.size() != 2 || !okW || !okH || w < 200 || h < 150 || w > 10000 || h > 10000)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--size: expected WxH between 200x150 and 10000x10000, got \"%1\"")
                             .arg(a.text("size")));
    return {static_cast<int>(w), static_cast<int>(h)};
}

}  // namespace

int experimentCommand(const QStringList& args) {
    const Arguments a(args, kExperimentOptions, {"quiet"});
    if (a.positional().size() != 1)
        throw UsageError(
            QCoreApplication::translate("CrawlerLabCli", "expected exactly one experiment FILE (*.experiment.json)"));
    if (!a.has("out"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--out DIR is required: the folder the CSVs and charts go to"));
    // The results are a folder of CSVs, JSON and charts: no single stream can hold them.
    if (a.text("out") == QLatin1String("-"))
        throw UsageError(QCoreApplication::translate(
            "CrawlerLabCli",
            "--out -: the results are a folder of CSV, JSON and chart files, not one output; "
            "give a folder"));
    const int threads = static_cast<int>(a.integer("threads", 0, 1, 1024));
    const QSize size = chartSize(a);
    QString error;
    const std::optional<ExperimentSpec> spec = loadExperiment(a.positional()[0], &error);
    if (!spec) throw UsageError(error);
    const QDir dir(a.text("out"));
    // Made before the runs, so that a folder that cannot be made fails at once, not after them; taken back when
    // the command fails before it wrote into it (a plugin the file names wrongly), so no empty folder is left.
    struct FoldersMadeForOut {
        QStringList made;
        bool written = false;
        ~FoldersMadeForOut() {
            if (!written) removeEmptyFolders(made);
        }
    } folders;
    if (!makeFolder(dir.path(), &error, &folders.made)) throw RunFailure(QStringLiteral("--out ") + error);

    PluginSetup plugins;
    ExperimentRunner runner(plugins.registry());
    ExperimentOptions options;
    options.threads = threads;
    const bool quiet = a.has("quiet");
    options.progress = [quiet](int done, int total) {
        // One line per 5 %: readable in a terminal and in a log file alike.
        if (!quiet && (done == total || done * 20 / total != (done - 1) * 20 / total))
            err(QString("run %1 of %2\n").arg(done).arg(total));
    };
    interrupted = &runner;
    // A SIGINT the caller ignores (nohup, a background job) stays ignored, as it does in the other commands.
    const auto before = std::signal(SIGINT, onInterrupt);
    if (before == SIG_IGN) std::signal(SIGINT, SIG_IGN);
    std::optional<ExperimentResults> results = runner.run(*spec, options, &error);
    std::signal(SIGINT, before == SIG_IGN ? SIG_IGN : SIG_DFL);
    interrupted = nullptr;
    // A plugin that failed at the start is a run-time failure, as in `learn`; anything else the file's mistake.
    if (!results && runner.stoppedByAPluginAtTheStart())
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(a.positional()[0], error));
    if (!results)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "%1: %2").arg(a.positional()[0], error));
    if (results->cancelled) err("\ninterrupted: writing the runs that finished\n");
    // A run a plugin stopped is left out of the summary; say which and why, in the words `learn` uses.
    int stopped = 0;
    if (!results->cancelled)
        for (const RunResult& run : results->runs) {
            if (run.failure.isEmpty()) continue;
            ++stopped;
            err(QCoreApplication::translate("CrawlerLabCli", "%1: the run stopped: %2")
                    .arg(displayText(QCoreApplication::translate("CrawlerLabCli", "%1, seed %2")
                                         .arg(spec->valueLabel(run.valueIndex))
                                         .arg(run.seed)),
                         run.failure) +
                "\n");
        }
    const int total = spec->runCount();
    // With every run stopped there is nothing to summarise: a table of zeros would look like a result.
    if (stopped == total)
        throw RunFailure(QCoreApplication::translate("CrawlerLabCli",
                                                     "%1: all %2 runs stopped (see above); nothing "
                                                     "was written")
                             .arg(a.positional()[0])
                             .arg(total));

    folders.written = true;  // a report that fails halfway keeps what it wrote, and so its folder
    if (!writeExperimentReport(*results, plugins.registry(), dir.path(), size, &error)) throw RunFailure(error);

    out(QString("%1: %2 runs (%3 values x %4 seeds) in %5 s\n")
            .arg(displayText(spec->name))
            .arg(total)
            .arg(spec->valueCount())
            .arg(spec->seeds.size())
            .arg(results->seconds, 0, 'f', 2));
    out(summaryTable(*results));
    out(QString("written to %1\n").arg(QDir::toNativeSeparators(dir.absolutePath())));
    if (results->cancelled) return 130;
    if (stopped == 0) return 0;
    // Some runs failed: the results are written, but a script must not take them for a complete experiment.
    err(QCoreApplication::translate("CrawlerLabCli",
                                    "crawlerlab-cli experiment: %1 of %2 runs stopped (see above) and are left out "
                                    "of the summary\n")
            .arg(stopped)
            .arg(total));
    return 1;
}

}  // namespace crawlerlab::cli

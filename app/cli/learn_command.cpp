// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `learn`: an algorithm plugin learns on an environment plugin through the
// sdk Runner, printing its progress and the learned cycle; optionally one CSV
// row per step.
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>

#include "arguments.h"
#include "commands.h"
#include "plugin_setup.h"
#include "sdk/runner/runner.h"
#include "sdk/runner/step_log_csv.h"
#include "world_text.h"

namespace crawlerlab::cli {

using namespace core;

namespace {
// docs/cli.md, `learn`: an episode that has not ended after this many steps starts again at the start cell.
const long long kEpisodeStepLimit = 10000;

const QSet<QString> kLearnOptions = {"algorithm", "steps", "episodes", "epsilon", "alpha",
                                     "gamma",     "seed",  "csv",      "window",  "set"};

QString progressLine(const RunSnapshot& s, const World& world) {
    const CycleReport c = cycleOf(world, s.agent.policy.data(), world.start);
    return QString("step %1  episodes %2  moving-average reward %3  greedy cycle %4\n")
        .arg(s.steps, 7)
        .arg(s.episodes)
        .arg(s.movingAverage, 7, 'f', 4)
        .arg(c.cycle.found ? QString("%1 steps, average %2").arg(c.cycle.length).arg(c.cycle.averageReward, 0, 'f', 4)
                           : QString("none"));
}

}  // namespace

int learnCommand(const QStringList& args) {
    const Arguments a(args, kLearnOptions, {"json", "quiet"});
    if (a.positional().size() != 1)
        throw UsageError(QCoreApplication::translate(
            "CrawlerLabCli", "expected exactly one WORLD (a file, preset:NAME or crawler:NAME)"));
    if (a.has("steps") && a.has("episodes"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "give --steps or --episodes, not both"));
    // Both would be standard output, one after the other, which no reader could take apart.
    if (a.text("csv") == QLatin1String("-") && a.has("json"))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--csv - and --json: only one of them can be standard output"));
    const long long steps = a.integer("steps", 1000, 1, 1000000000LL);
    const long long episodes = a.integer("episodes", 0, 1, 100000000LL);
    const uint32_t seed = static_cast<uint32_t>(a.integer("seed", 1, 0, 4294967295LL));
    const bool quiet = a.has("quiet") || a.has("json");

    PluginSetup plugins;
    LearningSetup setup = plugins.learningSetup(a, seed);
    const World world = *setup.environment->model();
    // Counting episodes where none can end would never stop.
    if (episodes > 0 && !world.endsEpisodes())
        throw UsageError(QCoreApplication::translate("CrawlerLabCli",
                                                     "--episodes: %1 has no terminal cell and no dead end, so an "
                                                     "episode never ends; use --steps N")
                             .arg(a.positional()[0]));

    RunnerOptions options;
    options.movingAverageWindow = static_cast<int>(a.integer("window", 50, 1, 1000000));
    // Episodic worlds, and every run counted in episodes, cut an episode that wanders too long; the crawler's
    // task never ends.
    options.episodeStepLimit = setup.episodic || episodes > 0 ? kEpisodeStepLimit : 0;
    options.names = setup.names;
    // The CSV has every step, so the log must keep them all.
    options.metricCapacity = a.has("csv") ? std::numeric_limits<long long>::max() : options.metricCapacity;
    Runner runner;
    QString error;
    // A plugin that fails at the start is a run-time failure; an agent that refuses the world, a bad choice.
    if (!runner.setup(std::move(setup.environment), std::move(setup.agent), options, &error)) {
        if (runner.failedAtStart()) throw RunFailure(error);
        throw UsageError(error);
    }

    // `--csv -`: the CSV is the whole of standard output; everything else the command prints goes to standard error.
    const bool csvToStdout = a.text("csv") == QLatin1String("-");
    void (*const print)(const QString&) = csvToStdout ? err : out;
    // Standard output gets the CSV's rows as the run goes on: a reader that stops reading (`| head`) ends the run
    // at the next chunk instead of after all of it. (The runner still keeps every row: it hands them out from its log.)
    StepLogCsv streamed(LogRows::Steps);
    long long streamedTo = 0;
    // Ten chunks, a progress line after each.
    for (int chunk = 1; chunk <= 10; ++chunk) {
        if (episodes > 0) {
            const long long target = episodes * chunk / 10 - runner.snapshot().episodes;
            if (target > 0) runner.runEpisodes(target);
        } else {
            const long long target = steps * chunk / 10 - runner.snapshot().steps;
            if (target > 0) runner.run(target);
        }
        runner.waitForIdle();
        const RunSnapshot s = runner.snapshot();
        if (!s.failure.isEmpty())
            throw RunFailure(QCoreApplication::translate("CrawlerLabCli", "the run stopped: %1").arg(s.failure));
        if (csvToStdout) {
            std::vector<StepMetrics> rows = runner.stepsAfter(streamedTo);
            if (!rows.empty()) streamedTo = rows.back().step;
            streamed.addSteps(rows, world.cols);
            out(QString::fromUtf8(streamed.takeText()));
        }
        // A closed output stops the run here, not after it: main() says why.
        if (standardOutputLost()) return 1;
        if (!quiet) print(progressLine(s, world));
        if (standardOutputLost()) return 1;
    }
    const RunSnapshot s = runner.snapshot();
    if (a.has("csv") && !csvToStdout) {
        StepLogCsv csv(LogRows::Steps);
        csv.add(runner.metrics(), world.cols);
        if (!csv.save(a.text("csv"), &error))
            throw RunFailure(QStringLiteral("--csv ") + error);  // "--csv PATH: reason"
    }

    const CycleReport cycle = cycleOf(world, s.agent.policy.data(), world.start);
    if (a.has("json")) {
        QJsonObject o = policyJson(world, s.agent.values.data(), s.agent.policy.data(), cycle);
        o["steps"] = s.steps;
        o["episodes"] = s.episodes;
        o["total_reward"] = s.cumulative;
        print(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) + "\n");
    } else {
        if (!a.has("quiet")) print(valueTableText(world, s.agent.values.data(), s.agent.policy.data()));
        print(QString("after %1 steps (%2 episodes), total reward %3\nlearned cycle: %4\n")
                  .arg(s.steps)
                  .arg(s.episodes)
                  .arg(s.cumulative, 0, 'f', 3)
                  .arg(cycleText(world, cycle)));
    }
    return 0;
}

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "grader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include "grading_checks.h"
#include "isolated_run.h"
#include "sdk/number_text.h"

namespace crawlerlab::grading {

namespace {

// As `crawlerlab-cli learn` runs it (docs/cli.md): an episode that wanders this long starts again.
const long long kEpisodeStepLimit = 10000;

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// A word of a shell command as it can be pasted: quoted when it holds anything but plain path characters.
QString shellWord(const QString& word) {
    for (const QChar c : word)
        if (!(c.isLetterOrNumber() || QStringLiteral("/._-:+=,").contains(c)))
            return QLatin1Char('\'') + QString(word).replace(QLatin1Char('\''), QStringLiteral("'\\''")) +
                   QLatin1Char('\'');
    return word;
}

// The world and seed of a failure, and for a world the CLI can name the command that runs the same agent.
QString reproduction(const GradingTest& t, const QString& algorithm, uint32_t seed) {
    QString text = Text::tr("world %1, agent seed %2").arg(t.world.text).arg(seed);
    if (t.world.cliWorld.isEmpty() || (t.steps == 0 && t.episodes == 0)) return text;
    QString command = QStringLiteral("crawlerlab-cli learn %1 --algorithm %2 --seed %3")
                          .arg(shellWord(t.world.cliWorld), shellWord(algorithm))
                          .arg(seed);
    command +=
        t.steps > 0 ? QStringLiteral(" --steps %1").arg(t.steps) : QStringLiteral(" --episodes %1").arg(t.episodes);
    if (t.gamma) command += QStringLiteral(" --gamma %1").arg(shortestText(*t.gamma));
    QStringList set;
    for (auto it = t.parameters.cbegin(); it != t.parameters.cend(); ++it)
        set << it.key() + QLatin1Char('=') + it.value().toString();
    if (!set.isEmpty()) command += QStringLiteral(" --set ") + shellWord(set.join(QLatin1Char(',')));
    return text + QStringLiteral(": ") + command;
}

// The determinism check's two runs of each seed, in two worker processes: what one process keeps the same
// between its runs (Python's string hashes, salted once per process; addresses) must not make them agree. The
// hash salts are set, and differ, so that the check gives the same verdict every time it is run.
IsolatedOutcome runTwice(const WorkerCommand& worker, const WorkerJob& job, IsolationLimits limits) {
    WorkerJob half = job;
    half.runs.clear();
    for (size_t k = 0; k < job.runs.size(); k += 2) half.runs.push_back(job.runs[k]);
    limits.environment[QStringLiteral("PYTHONHASHSEED")] = QStringLiteral("1");
    IsolatedOutcome first = runIsolated(worker, half, limits);
    if (!first.failure.isEmpty()) return first;
    limits.environment[QStringLiteral("PYTHONHASHSEED")] = QStringLiteral("2");
    const IsolatedOutcome second = runIsolated(worker, half, limits);
    IsolatedOutcome both;
    both.failure = second.failure;
    both.seconds = first.seconds + second.seconds;
    if (both.failure.isEmpty())
        for (size_t k = 0; k < half.runs.size(); ++k) {
            both.runs.push_back(first.runs[k]);
            both.runs.push_back(second.runs[k]);
        }
    return both;
}

// A worker that died before it loaded the agent: did the memory limit stop the runtime itself (the dynamic
// loader, the Python interpreter)? A compiled plugin's runtime is the worker: it is probed at the limit with a
// built-in agent in the student's place, since the plugin's own static objects count against the student. A
// script needs its interpreter, which loads with the script: then loading it alone, with room to spare, works.
bool startsWithMoreMemory(const WorkerCommand& worker, WorkerJob job, IsolationLimits limits) {
    job.runs.clear();
    if (!job.algorithm.endsWith(QLatin1String(".py"))) {
        job.algorithm = QStringLiteral("qlearning");
        job.parameters.clear();
        if (runIsolated(worker, job, limits).agentLoaded) return false;
    }
    limits.memoryMb = qMax(4096, limits.memoryMb * 4);
    return runIsolated(worker, job, limits).agentLoaded;
}
}  // namespace

double GradeReport::earned() const {
    double sum = 0;
    for (const TestReport& t : tests) sum += t.passed ? t.points : 0;
    return sum;
}

double GradeReport::total() const {
    double sum = 0;
    for (const TestReport& t : tests) sum += t.points;
    return sum;
}

int GradeReport::failures() const {
    int n = 0;
    for (const TestReport& t : tests) n += t.passed ? 0 : 1;
    return n;
}

GradeReport grade(const Assignment& assignment, const QString& algorithm, const WorkerCommand& worker,
                  const std::vector<Reference>* references, const std::function<void(const TestReport&)>& progress,
                  bool alone) {
    GradeReport report;
    report.assignment = assignment.name;
    report.submission = algorithm;
    QString file = QFileInfo(algorithm).absoluteFilePath();
    QTemporaryDir own;
    if (alone) {
        const QString copy = QDir(own.path()).filePath(QFileInfo(algorithm).fileName());
        if (!own.isValid() || !QFile::copy(file, copy)) {
            report.assignmentError =
                Text::tr("the grader could not make a temporary folder: %1").arg(own.errorString());
            return report;
        }
        file = copy;
    }
    for (const GradingTest& t : assignment.tests) {
        WorkerJob job;
        job.world = t.world.world;
        job.algorithm = file;
        job.parameters = t.parameters;
        if (t.gamma) job.parameters[QStringLiteral("gamma")] = shortestText(*t.gamma);
        job.runs = runRequests(t);
        job.episodeStepLimit = t.world.world.endsEpisodes() || t.episodes > 0 ? kEpisodeStepLimit : 0;
        job.hideModel = t.steps > 0 || t.episodes > 0;
        IsolationLimits limits;
        limits.seconds = t.timeLimit;
        limits.memoryMb = t.memoryLimitMb;
        // Python salts its string hashes afresh in every process, so the order of a set of strings, and what an
        // agent does with it, could change between two runs of the grader: every worker gets the same salt, and a
        // grade is the same when it is run again (the determinism check sets salts of its own).
        limits.environment[QStringLiteral("PYTHONHASHSEED")] = QStringLiteral("0");
        const IsolatedOutcome outcome =
            t.check == CheckKind::Determinism ? runTwice(worker, job, limits) : runIsolated(worker, job, limits);
        if (!outcome.failure.isEmpty() && !outcome.agentLoaded && !outcome.timedOut && !outcome.answered &&
            startsWithMoreMemory(worker, job, limits)) {
            report.assignmentError =
                QStringLiteral("tests[%1] \"%2\": ").arg(&t - assignment.tests.data()).arg(t.name) +
                Text::tr(
                    "the memory limit of %1 MB is too low for the agent's runtime to start (it loads with more); "
                    "raise memory_limit_mb")
                    .arg(t.memoryLimitMb);
            return report;
        }

        TestReport r;
        r.name = t.name;
        r.check = checkName(t.check);
        r.points = t.points;
        r.seconds = outcome.seconds;
        Verdict verdict;
        if (!outcome.failure.isEmpty()) {
            verdict.reason = outcome.failure;
            verdict.seed = t.seeds.front();
        } else {
            const size_t i = static_cast<size_t>(&t - assignment.tests.data());
            verdict = references && i < references->size() ? judge(t, outcome.runs, (*references)[i])
                                                           : judge(t, outcome.runs);
        }
        r.passed = verdict.passed;
        if (!r.passed) {
            r.reason = verdict.reason;
            // A traceback or a loader's error names the file the worker loaded: for a copy, a temporary folder's
            // new name on every run. The report names the student's own file, and is the same every time.
            if (file != QFileInfo(algorithm).absoluteFilePath()) r.reason.replace(file, algorithm);
            // An allocation that failed under RLIMIT_AS reads as an exception; say which limit it met.
            if (r.reason.contains(QLatin1String("bad_alloc")) || r.reason.contains(QLatin1String("MemoryError")))
                r.reason += Text::tr(" (the memory limit is %1 MB)").arg(t.memoryLimitMb);
            r.reproduce = reproduction(t, algorithm, verdict.seed);
        }
        if (progress) progress(r);
        report.tests.push_back(std::move(r));
    }
    return report;
}

}  // namespace crawlerlab::grading

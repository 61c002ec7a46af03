// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `grade`: runs an assignment's tests of one student's agent, or of every submission in a folder, and prints the
// report (docs/grading.md); each test runs in a `grade-worker` child of this same program.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

#include "app/grading/grade_report.h"
#include "app/grading/grader.h"
#include "app/grading/isolated_run.h"
#include "app/grading/output_overlap.h"
#include "app/grading/output_target.h"
#include "app/grading/reference_values.h"
#include "app/grading/submission_folder.h"
#include "app/grading/worker_namespace.h"
#include "arguments.h"
#include "commands.h"

namespace crawlerlab::cli {

using namespace grading;

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(CrawlerLabCli)
};

// Every test failed with the same reason: a submission that could not be run at all still gets its row.
GradeReport ungradable(const Assignment& a, const Submission& s) {
    GradeReport r;
    r.assignment = a.name;
    r.submission = s.label;
    for (const GradingTest& t : a.tests)
        r.tests.push_back({t.name, checkName(t.check), t.points, false, s.problem, {}, 0});
    return r;
}

// An output that cannot be written is found before grading a class for minutes, not after: its folder must be
// there and writable, and the path must not be a folder. A device or a pipe (/dev/stdout) is written into, `-` is
// standard output. A folder named as the file is a usage error; a file that cannot be made is a run-time failure,
// as for every other output (docs/cli.md, "Exit codes").
void checkOutput(const Arguments& a, const char* option) {
    if (!a.has(option)) return;
    const QString path = a.text(option);
    if (path == QLatin1String("-")) return;
    const QFileInfo target(path);
    const auto fail = [&](const QString& why) {
        throw RunFailure(QStringLiteral("--%1 %2: ").arg(QLatin1String(option), path) + why);
    };
    if (target.isDir())
        throw UsageError(QStringLiteral("--%1 %2: ").arg(QLatin1String(option), path) + Text::tr("is a folder"));
    if (target.exists() && !target.isFile()) return;
    const QFileInfo folder(target.absolutePath());
    if (!folder.isDir()) fail(Text::tr("the folder %1 does not exist").arg(folder.filePath()));
    if (!folder.isWritable()) fail(Text::tr("the folder %1 is not writable").arg(folder.filePath()));
    if (target.exists() && !target.isWritable()) fail(Text::tr("the file is not writable"));
}

// What an output is, fixed before grading (output_target.h): a file that cannot be written is a run-time failure,
// as for every other output (docs/cli.md, "Exit codes").
std::unique_ptr<OutputTarget> openOutput(const Arguments& a, const char* option) {
    if (!a.has(option)) return nullptr;
    QString error;
    std::unique_ptr<OutputTarget> target = OutputTarget::open(a.text(option), &error);
    if (!target) throw RunFailure(QStringLiteral("--%1 %2: %3").arg(QLatin1String(option), a.text(option), error));
    return target;
}

// `-` is standard output (the report then goes to standard error).
void save(const char* option, const Arguments& a, OutputTarget* target, const QByteArray& data) {
    if (!target) return;
    if (target->kind() == OutputTarget::Kind::StandardOutput) {
        out(QString::fromUtf8(data));
        return;
    }
    QString error;
    if (!target->write(data, &error))
        throw RunFailure(QStringLiteral("--%1 %2: %3").arg(QLatin1String(option), a.text(option), error));
}

}  // namespace

int gradeCommand(const QStringList& args) {
    const Arguments a(args, {"algorithm", "submissions", "summary", "junit"}, {"json"});
    if (a.positional().size() != 1) throw UsageError(Text::tr("expected exactly one ASSIGNMENT file"));
    if (a.has("algorithm") == a.has("submissions"))
        throw UsageError(Text::tr("give --algorithm FILE or --submissions DIR (one of them)"));
    if (a.has("summary") && !a.has("submissions")) throw UsageError(Text::tr("--summary needs --submissions DIR"));
    if (a.text("junit") == QLatin1String("-") && a.text("summary") == QLatin1String("-"))
        throw UsageError(Text::tr("--junit - and --summary -: only one of them can be standard output"));
    // With `-` the file is the whole of standard output, and the report goes to standard error.
    const bool fileToStdout = a.text("junit") == QLatin1String("-") || a.text("summary") == QLatin1String("-");
    void (*const print)(const QString&) = fileToStdout ? err : out;
    QString error;
    const std::optional<Assignment> assignment = loadAssignment(a.positional()[0], &error);
    if (!assignment) throw UsageError(error);
    // A test whose expected values the planner cannot give is the teacher's to fix, before any student is graded.
    const std::vector<Reference> references = referencesOf(*assignment);
    const QString problem = referenceProblem(*assignment, references);
    if (!problem.isEmpty()) throw UsageError(assignment->file + QStringLiteral(": ") + problem);

    checkOutput(a, "summary");
    checkOutput(a, "junit");

    std::vector<Submission> submissions;
    if (a.has("algorithm")) {
        const QFileInfo f(a.text("algorithm"));
        if (f.isDir())
            throw UsageError(
                Text::tr("--algorithm %1: is a folder; give the agent file, or the folder as --submissions")
                    .arg(a.text("algorithm")));
        if (f.exists() && !f.isFile())
            throw UsageError(
                Text::tr("--algorithm %1: not a regular file (a pipe, a device or a socket)").arg(a.text("algorithm")));
        if (!f.isFile()) throw UsageError(Text::tr("--algorithm %1: no such file").arg(a.text("algorithm")));
        submissions.push_back({a.text("algorithm"), a.text("algorithm"), QString()});
    } else {
        if (!QFileInfo(a.text("submissions")).isDir())
            throw UsageError(Text::tr("--submissions %1: not a folder").arg(a.text("submissions")));
        submissions = submissionsIn(a.text("submissions"));
        if (submissions.empty())
            throw UsageError(Text::tr("--submissions %1: no agent files (.py, .so) or student folders in it")
                                 .arg(a.text("submissions")));
    }

    const QString overlap = outputOverlap({{"summary", a.text("summary")}, {"junit", a.text("junit")}},
                                          assignment->file, a.text("algorithm"), a.text("submissions"));
    if (!overlap.isEmpty()) throw UsageError(overlap);
    const std::unique_ptr<OutputTarget> summary = openOutput(a, "summary");
    const std::unique_ptr<OutputTarget> junit = openOutput(a, "junit");

    QString why;
    if (!agentNamespaceAvailable(&why))
        err(Text::tr("crawlerlab-cli grade: warning: the agents run without namespaces of their own (%1), so an "
                     "agent can signal the grader")
                .arg(why) +
            QLatin1Char('\n'));
    WorkerCommand worker{QCoreApplication::applicationFilePath(), {}};
    if (!chosenLanguageCode().isEmpty()) worker.arguments << QStringLiteral("--language") << chosenLanguageCode();
    std::vector<GradeReport> reports;
    for (const Submission& s : submissions) {
        GradeReport r = s.problem.isEmpty() ? grade(*assignment, s.file, worker, &references, {}, s.alone)
                                            : ungradable(*assignment, s);
        if (!r.assignmentError.isEmpty()) throw UsageError(assignment->file + QStringLiteral(": ") + r.assignmentError);
        r.submission = s.label;
        if (a.has("json"))
            print(QString::fromUtf8(QJsonDocument(reportJson(r)).toJson(QJsonDocument::Compact)) + QLatin1Char('\n'));
        else
            print(reportText(r) + (submissions.size() > 1 ? QStringLiteral("\n") : QString()));
        reports.push_back(std::move(r));
    }
    if (junit) save("junit", a, junit.get(), junitXml(reports));
    if (summary) save("summary", a, summary.get(), summaryCsv(*assignment, reports));
    // A failed test is a result of grading, not a failure of the grader: exit 3 (docs/cli.md, "Exit codes").
    for (const GradeReport& r : reports)
        if (r.failures() > 0) return 3;
    return 0;
}

int gradeWorkerCommand(const QStringList& args) {
    if (!args.isEmpty()) throw UsageError(QStringLiteral("expected no arguments (the job comes on stdin)"));
    return workerMain();
}

}  // namespace crawlerlab::cli

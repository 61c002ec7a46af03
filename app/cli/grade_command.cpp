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
#include "arguments.h"
#include "commands.h"
#include "sdk/atomic_save.h"

namespace crawlerlab::cli {

using namespace grading;

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(CrawlerLabCli)
};

bool isAgentFile(const QFileInfo& f) {
    return f.isFile() && (f.suffix() == QLatin1String("py") || f.suffix() == QLatin1String("so"));
}

// A folder's submissions: each agent file in it, and each subfolder's one agent file (a student's folder).
// A subfolder without exactly one is a submission that cannot be graded: `problem` says why.
struct Submission {
    QString label;
    QString file;
    QString problem;
};

std::vector<Submission> submissionsIn(const QString& folder) {
    std::vector<Submission> out;
    const QDir dir(folder);
    for (const QFileInfo& f : dir.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        if (isAgentFile(f)) {
            out.push_back({f.fileName(), f.filePath(), QString()});
        } else if (f.isDir()) {
            QStringList files;
            for (const QFileInfo& g : QDir(f.filePath()).entryInfoList(QDir::Files, QDir::Name))
                if (isAgentFile(g)) files << g.filePath();
            Submission s{f.fileName(), files.value(0), QString()};
            if (files.size() != 1)
                s.problem = files.isEmpty() ? Text::tr("no agent file (.py or .so) in the folder")
                                            : Text::tr("%1 agent files in the folder; expected one").arg(files.size());
            out.push_back(s);
        }
    }
    return out;
}

// Every test failed with the same reason: a submission that could not be run at all still gets its row.
GradeReport ungradable(const Assignment& a, const Submission& s) {
    GradeReport r;
    r.assignment = a.name;
    r.submission = s.label;
    for (const GradingTest& t : a.tests)
        r.tests.push_back({t.name, checkName(t.check), t.points, false, s.problem, {}, 0});
    return r;
}

// `-` is standard output (the report then goes to standard error); a file that cannot be written is a run-time
// failure, as for every other output (docs/cli.md, "Exit codes").
void save(const QString& option, const QString& path, const QByteArray& data) {
    if (path == QLatin1String("-")) {
        out(QString::fromUtf8(data));
        return;
    }
    QString error;
    if (!writeFileAtomically(path, data, &error))
        throw RunFailure(QStringLiteral("--%1 %2: %3").arg(option, path, error));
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

    std::vector<Submission> submissions;
    if (a.has("algorithm")) {
        const QFileInfo f(a.text("algorithm"));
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

    WorkerCommand worker{QCoreApplication::applicationFilePath(), {}};
    if (!chosenLanguageCode().isEmpty()) worker.arguments << QStringLiteral("--language") << chosenLanguageCode();
    std::vector<GradeReport> reports;
    for (const Submission& s : submissions) {
        GradeReport r = s.problem.isEmpty() ? grade(*assignment, s.file, worker) : ungradable(*assignment, s);
        r.submission = s.label;
        if (a.has("json"))
            print(QString::fromUtf8(QJsonDocument(reportJson(r)).toJson(QJsonDocument::Compact)) + QLatin1Char('\n'));
        else
            print(reportText(r) + (submissions.size() > 1 ? QStringLiteral("\n") : QString()));
        reports.push_back(std::move(r));
    }
    if (a.has("junit")) save(QStringLiteral("junit"), a.text("junit"), junitXml(reports));
    if (a.has("summary")) save(QStringLiteral("summary"), a.text("summary"), summaryCsv(*assignment, reports));
    // A failed test is a result of grading, not a failure of the grader: exit 3 (docs/cli.md, "Exit codes").
    for (const GradeReport& r : reports)
        if (r.failures() > 0) return 3;
    return 0;
}

int gradeWorkerCommand(const QStringList& args) {
    if (args.size() != 2) throw UsageError(QStringLiteral("expected JOB RESULT"));
    return workerMain(args[0], args[1]);
}

}  // namespace crawlerlab::cli

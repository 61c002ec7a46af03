// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What the grade command checks before it grades anyone: an assignment whose expected values the planner cannot
// give, and an output that cannot be written, end the command at once (exit 2) with the reason, before a class
// is graded for minutes in vain.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <utility>
#include <vector>

#include "tests/cli/cli_runner.h"

namespace crawlerlab::testing {
namespace {

const QString kAgent = QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/agents/well_behaved.py");

QString assignmentIn(const QTemporaryDir& dir, const QByteArray& test) {
    const QString path = dir.filePath(QStringLiteral("a.json"));
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "crawlerlab-assignment-1", "name": "A", "tests": [)" + test + "]}");
    return path;
}

TEST(GradingCliChecks, ATestWithoutConvergedValuesIsTheAssignmentsError) {
    QTemporaryDir dir;
    // At γ = 1 on a grid without a terminal no state's value has a limit.
    const QString a = assignmentIn(dir, R"({"name": "forever", "check": "values", "gamma": 1,
        "world": {"random": {"seed": 1, "rows": 3, "cols": 3, "terminals": 0}}})");
    const CliResult r = runCli({"grade", a, "--algorithm", kAgent}, {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(r.exitCode, 2) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("a.json: tests[0] \"forever\": at gamma 1 the planner's values diverge")))
        << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
}

TEST(GradingCliChecks, AnOutputNeverReplacesAnInput) {
    QTemporaryDir dir;
    const QString a =
        assignmentIn(dir, R"({"name": "t", "check": "determinism", "steps": 5, "world": "preset:cliff"})");
    const QString subs = dir.filePath(QStringLiteral("subs"));
    ASSERT_TRUE(QDir().mkpath(subs + "/bob"));
    ASSERT_TRUE(QFile::copy(kAgent, subs + "/alice.py"));
    ASSERT_TRUE(QFile::copy(kAgent, subs + "/bob/agent.py"));
    const QString summary = dir.filePath(QStringLiteral("s.csv"));
    const std::vector<std::pair<QStringList, QString>> cases = {
        {{"--submissions", subs, "--summary", subs + "/alice.py"}, "would replace or join a submission in " + subs},
        {{"--submissions", subs, "--junit", subs + "/bob/report.xml"}, "would replace or join a submission in " + subs},
        {{"--submissions", subs, "--summary", a}, "would replace the assignment file"},
        {{"--algorithm", subs + "/alice.py", "--junit", subs + "/../subs/alice.py"},
         "would replace the submission being graded"},
        {{"--submissions", subs, "--summary", summary, "--junit", summary}, "is also --summary's file"},
    };
    for (const auto& [options, expected] : cases) {
        const CliResult r = runCli(QStringList{"grade", a} + options, {QStringLiteral("LANGUAGE=en")});
        EXPECT_EQ(r.exitCode, 2) << options.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains(expected)) << r.err.toStdString();
        EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();  // before anyone is graded
    }
    QFile alice(subs + "/alice.py"), original(kAgent);
    ASSERT_TRUE(alice.open(QIODevice::ReadOnly) && original.open(QIODevice::ReadOnly));
    EXPECT_EQ(alice.readAll(), original.readAll());
}

TEST(GradingCliChecks, OutputsAreCheckedBeforeGrading) {
    QTemporaryDir dir;
    const QString a =
        assignmentIn(dir, R"({"name": "t", "check": "determinism", "steps": 5, "world": "preset:cliff"})");
    const QString missing = dir.filePath(QStringLiteral("missing/summary.csv"));
    const CliResult r =
        runCli({"grade", a, "--submissions", CRAWLERLAB_SOURCE_DIR "/tests/grading/solutions", "--summary", missing},
               {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(r.exitCode, 1) << "an output that cannot be made is a run-time failure";
    EXPECT_TRUE(r.err.contains(QStringLiteral("--summary ") + missing + QStringLiteral(": the folder ")))
        << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();  // no one was graded
    const CliResult folder = runCli({"grade", a, "--algorithm", kAgent, "--junit", dir.path()});
    EXPECT_EQ(folder.exitCode, 2);
    EXPECT_TRUE(folder.out.isEmpty()) << folder.out.toStdString();
    // An agent file that is a pipe is named as one, not as missing.
    const QString agentPipe = dir.filePath(QStringLiteral("agent.py"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(agentPipe).constData(), 0600), 0);
    const CliResult notAFile = runCli({"grade", a, "--algorithm", agentPipe}, {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(notAFile.exitCode, 2);
    EXPECT_EQ(
        notAFile.err.toStdString(),
        QStringLiteral("crawlerlab-cli grade: --algorithm %1: not a regular file (a pipe, a device or a socket)\n")
            .arg(agentPipe)
            .toStdString());
    // A named pipe that nobody reads is opened before grading, and refused after two seconds.
    const QString pipe = dir.filePath(QStringLiteral("grades.xml"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(pipe).constData(), 0600), 0);
    const CliResult unread =
        runCli({"grade", a, "--algorithm", kAgent, "--junit", pipe}, {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(unread.exitCode, 1);
    EXPECT_EQ(unread.err, QStringLiteral("crawlerlab-cli grade: --junit %1: it is a named pipe that no program reads "
                                         "from (waited 2 s)\n")
                              .arg(pipe));
    EXPECT_TRUE(unread.out.isEmpty()) << unread.out.toStdString();  // no one was graded
}

// A learning test's agent learns from its steps: a planner that reads the (hidden) world's model and solves it
// gets no model there, and scores nothing.
TEST(GradingCliChecks, ALearningTestGivesTheAgentNoModel) {
    QTemporaryDir dir;
    const QString a = assignmentIn(dir, R"({"name": "after steps", "check": "values", "steps": 5, "gamma": 0.9,
        "tolerance": 1000, "world": {"random": {"seed": 3, "rows": 3, "cols": 3, "terminals": 1}}},
        {"name": "planning", "check": "values", "gamma": 0.9, "parameters": {"sweeps": 1000},
         "world": {"random": {"seed": 3, "rows": 3, "cols": 3, "terminals": 1}}})");
    const CliResult r = runCli(
        {"grade", a, "--algorithm", CRAWLERLAB_SOLUTION_DIR "/libcrawlerlab_solution_value_iteration.so", "--json"},
        {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    const QJsonArray tests = r.json().value("tests").toArray();
    ASSERT_EQ(tests.size(), 2) << r.out.toStdString();
    EXPECT_TRUE(
        tests[0].toObject().value("reason").toString().contains(QStringLiteral("needs the environment's model")))
        << r.out.toStdString();
    EXPECT_TRUE(tests[1].toObject().value("passed").toBool()) << r.out.toStdString();
}

#ifdef CRAWLERLAB_WITH_PYTHON_AGENT  // the python plugin is built only with Python's development files
// A parameter the assignment sets and the student's script lacks: the list names the script's own parameters,
// not the python plugin's (file, time_limit), which the student never wrote.
TEST(GradingCliChecks, AMissingParameterListsTheScriptsOwn) {
    QTemporaryDir dir;
    const QString a = assignmentIn(dir, R"({"name": "t", "check": "determinism", "steps": 5, "world": "preset:cliff",
        "parameters": {"beta": 0.5}})");
    const CliResult none = runCli({"grade", a, "--algorithm", kAgent, "--json"}, {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(none.json().value("tests").toArray().first().toObject().value("reason").toString().toStdString(),
              "the agent has no parameter beta (it has none)")
        << none.out.toStdString();
    const CliResult some =
        runCli({"grade", a, "--algorithm", CRAWLERLAB_SOURCE_DIR "/tests/grading/solutions/q_learning.py", "--json"},
               {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(some.json().value("tests").toArray().first().toObject().value("reason").toString().toStdString(),
              "the agent has no parameter beta (it has: alpha, gamma, epsilon)")
        << some.out.toStdString();
}
#endif

#ifndef CRAWLERLAB_SANITIZED_BUILD  // the sanitizer build grades without the memory limit
TEST(GradingCliChecks, AMemoryLimitTheRuntimeCannotStartInIsTheAssignmentsError) {
    QTemporaryDir dir;
    // 64 MB, the least a file may give, is too little for the worker's libraries (Qt's ICU data alone is 30 MB).
    const QString a = assignmentIn(dir, R"({"name": "t", "check": "determinism", "steps": 5, "world": "preset:cliff",
        "memory_limit_mb": 64})");
    const CliResult r = runCli({"grade", a, "--algorithm", kAgent}, {QStringLiteral("LANGUAGE=en")});
    EXPECT_EQ(r.exitCode, 2) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("tests[0] \"t\": the memory limit of 64 MB is too low")))
        << r.err.toStdString();
}
#endif

}  // namespace
}  // namespace crawlerlab::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Isolation: deliberately broken agents, C++ plugins and Python files, graded by the real CLI. A crash, a hang,
// an exception, a memory blow-up, an output flood, an early exit or a fork fails the test that met it, with the
// reason; garbage on stdout changes nothing. The grader itself always finishes with its report.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>

#include "tests/cli/cli_runner.h"

namespace crawlerlab::testing {
namespace {

[[maybe_unused]] const QString kAssignment =
    QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/data/isolation.assignment.json");

// One JSON report per submission, by the submission's file name.
[[maybe_unused]] QMap<QString, QJsonObject> reportsOf(const CliResult& r) {
    QMap<QString, QJsonObject> reports;
    for (const QString& line : r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        const QJsonObject o = QJsonDocument::fromJson(line.toUtf8()).object();
        reports[o.value("submission").toString()] = o;
    }
    return reports;
}

[[maybe_unused]] QString firstReason(const QJsonObject& report) {
    return report.value("tests").toArray().first().toObject().value("reason").toString();
}

#ifndef CRAWLERLAB_SANITIZED_BUILD  // tests/grading/CMakeLists.txt says why
TEST(GradingIsolation, BrokenCppPluginsFailTheirTestsWithTheReason) {
    const CliResult r = runCli({"grade", kAssignment, "--submissions", CRAWLERLAB_MISBEHAVING_PLUGIN_DIR, "--json"});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    const QMap<QString, QJsonObject> reports = reportsOf(r);
    ASSERT_EQ(reports.size(), 4) << r.out.toStdString();
    for (const QJsonObject& report : reports) {
        EXPECT_EQ(report.value("points").toDouble(), 0);
        EXPECT_EQ(report.value("max_points").toDouble(), 2);
    }
    const QString crash = firstReason(reports.value("libcrawlerlab_test_grading_crashes.so"));
    EXPECT_TRUE(crash.startsWith(QStringLiteral("the agent's process crashed (signal 11, Segmentation fault)")))
        << crash.toStdString();
    EXPECT_EQ(firstReason(reports.value("libcrawlerlab_test_grading_hangs.so")),
              QStringLiteral("did not finish within the time limit of 4 s"));
    const QString hog = firstReason(reports.value("libcrawlerlab_test_grading_hogs_memory.so"));
    EXPECT_TRUE(hog.contains(QStringLiteral("std::bad_alloc"))) << hog.toStdString();
    EXPECT_TRUE(hog.endsWith(QStringLiteral("(the memory limit is 200 MB)"))) << hog.toStdString();
    // Too big for the limit before it is even loaded: the worker's runtime alone fits, so it is the student's
    // failure, not the assignment's.
    const QString loadHog = firstReason(reports.value("libcrawlerlab_test_grading_hogs_memory_when_loaded.so"));
    EXPECT_TRUE(loadHog.startsWith(QStringLiteral("the agent's process crashed (signal 6, Aborted)")))
        << loadHog.toStdString();
}

TEST(GradingIsolation, TheReportSpeaksGermanAndSoDoesTheWorker) {
    const CliResult r = runCli({"--language", "de", "grade", kAssignment, "--algorithm",
                                CRAWLERLAB_MISBEHAVING_PLUGIN_DIR "/libcrawlerlab_test_grading_hogs_memory.so"});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    const QStringList lines = r.out.split(QLatin1Char('\n'));
    ASSERT_EQ(lines.size(), 6) << r.out.toStdString();
    EXPECT_EQ(lines[1], QStringLiteral("FEHLGESCHLAGEN  0/2  repeats itself"));
    // The stepper's message comes from the worker process, which was given the same language.
    EXPECT_EQ(lines[2],
              QStringLiteral("      im ersten Schritt: der Agent test-misbehaving hat in act() eine Ausnahme geworfen: "
                             "std::bad_alloc (die Speichergrenze ist 200 MB)"));
    EXPECT_TRUE(lines[3].startsWith(QStringLiteral("      zum Nachvollziehen: Welt Zufallswelt, Seed 5: 3x3")));
    EXPECT_EQ(lines[4], QStringLiteral("gesamt: 0 von 2 Punkten (0,0 %), 0 von 1 Tests bestanden"));
}

#endif

#ifdef CRAWLERLAB_WITH_PYTHON_AGENT  // the python plugin is built only with Python's development files
TEST(GradingIsolation, BrokenPythonAgentsFailTheirTestsWithTheReason) {
    QTemporaryDir dir;
    // A descriptor the grader inherits, not closed on exec: uses_stray_descriptor.py must not find it open.
    const int stray = ::open("/dev/null", O_RDONLY);
    ASSERT_GE(stray, 3);
    const CliResult r =
        runCli({"grade", kAssignment, "--submissions", CRAWLERLAB_SOURCE_DIR "/tests/grading/agents", "--json"},
               {QStringLiteral("LANGUAGE=en"),
                // Each file is graded alone, without its neighbours on the import path; the base class they
                // share comes the way a teacher's library would, by PYTHONPATH.
                QStringLiteral("PYTHONPATH=" CRAWLERLAB_SOURCE_DIR "/tests/grading/agents"),
                QStringLiteral("STRAY_FD=%1").arg(stray)});
    ::close(stray);
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    const QMap<QString, QJsonObject> reports = reportsOf(r);
    ASSERT_EQ(reports.size(), 15) << r.out.toStdString();  // nothing the agents printed got in between the lines
    EXPECT_FALSE(r.out.contains(QStringLiteral("garbage")));

    // Well behaved, chatty on stdout, or trying to stop or kill the grader: full points.
    for (const char* good : {"well_behaved.py", "chatty.py", "signals_grader.py", "writes_process_memory.py"})
        EXPECT_EQ(reports.value(good).value("points").toDouble(), 2)
            << good << firstReason(reports.value(good)).toStdString();

    const auto reason = [&](const char* file) { return firstReason(reports.value(file)); };
    EXPECT_TRUE(
        reason("crashes.py").startsWith(QStringLiteral("the agent's process crashed (signal 11, Segmentation fault)")))
        << reason("crashes.py").toStdString();
    EXPECT_TRUE(reason("crashes.py").contains(QStringLiteral("crashes.py\", line 11 in act")))
        << reason("crashes.py").toStdString();
    EXPECT_EQ(reason("hangs.py"), QStringLiteral("did not finish within the time limit of 4 s"));
    // The agent is one process, which the memory limit covers whole: a child process, with a limit of its own,
    // cannot be started.
    EXPECT_TRUE(reason("forks.py")
                    .contains(QStringLiteral(
                        "forks.py, line 14, in __init__: PermissionError: [Errno 1] Operation not permitted")))
        << reason("forks.py").toStdString();
    EXPECT_TRUE(
        reason("raises.py").contains(QStringLiteral("raises.py, line 9, in learn: KeyError: \"the student's bug\"")))
        << reason("raises.py").toStdString();
    EXPECT_TRUE(reason("hogs_memory.py").contains(QStringLiteral("MemoryError")))
        << reason("hogs_memory.py").toStdString();
    EXPECT_TRUE(reason("hogs_memory.py").endsWith(QStringLiteral("(the memory limit is 200 MB)")));
    // The grader went on after each failure: every submission has its report and its one test.
    for (const QJsonObject& report : reports) EXPECT_EQ(report.value("tests").toArray().size(), 1);
    // Its two runs agree within one process; in the check's two processes, with their own hash salts, they do not.
    EXPECT_TRUE(reason("hash_order.py").startsWith(QStringLiteral("the two runs end with different values")))
        << reason("hash_order.py").toStdString();
    EXPECT_EQ(reason("floods_stderr.py"), QStringLiteral("the agent wrote more than 16 MB of output"));
    EXPECT_EQ(reason("floods_stderr_at_once.py"), QStringLiteral("the agent wrote more than 16 MB of output"));
    EXPECT_TRUE(reason("exits.py")
                    .startsWith(QStringLiteral("the agent's process ended (exit code 0) before the test finished")))
        << reason("exits.py").toStdString();
    EXPECT_EQ(reason("replaces_stderr.py"), QStringLiteral("the agent's process ended (exit code 1) before the test "
                                                           "finished\nthe line before the swap"));
}

TEST(GradingIsolation, ThePythonPluginsMessagesSpeakGermanToo) {
    QTemporaryDir dir;
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("frank")));  // a student's folder without an agent file
    QFile noAgent(dir.filePath(QStringLiteral("noagent.py")));
    ASSERT_TRUE(noAgent.open(QIODevice::WriteOnly) && noAgent.write("x = 1\n") == 6);
    noAgent.close();
    const CliResult r = runCli({"--language", "de", "grade", kAssignment, "--submissions", dir.path()});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    // The folder's row has nothing to reproduce, so no "zum Nachvollziehen:" line; the German decimal comma.
    EXPECT_EQ(r.out, QStringLiteral("Isolation: Bewertung von frank\n"
                                    "FEHLGESCHLAGEN  0/2  repeats itself\n"
                                    "      keine Agentendatei (.py oder .so) im Ordner\n"
                                    "gesamt: 0 von 2 Punkten (0,0 %), 0 von 1 Tests bestanden\n\n"
                                    "Isolation: Bewertung von noagent.py\n"
                                    "FEHLGESCHLAGEN  0/2  repeats itself\n"
                                    "      noagent.py definiert keine Klasse Agent (die Klasse, die das "
                                    "Python-Plugin ausführt)\n"
                                    "      zum Nachvollziehen: Welt Zufallswelt, Seed 5: 3x3, Schlupf 0, Wände 0, "
                                    "Endzellen 1, Klippen 0, Seed des Agenten 1\n"
                                    "gesamt: 0 von 2 Punkten (0,0 %), 0 von 1 Tests bestanden\n\n"));
}

TEST(GradingIsolation, ASubmissionCannotImportAnotherStudentsFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(QFile::copy(CRAWLERLAB_SOURCE_DIR "/tests/grading/agents/well_behaved.py", dir.filePath("bob.py")));
    QFile eve(dir.filePath(QStringLiteral("eve.py")));
    ASSERT_TRUE(eve.open(QIODevice::WriteOnly));
    eve.write("from bob import Agent  # bob's hand-in, beside this one\n");
    eve.close();
    const CliResult r = runCli({"grade", kAssignment, "--submissions", dir.path(), "--json"});
    const QMap<QString, QJsonObject> reports = reportsOf(r);
    ASSERT_EQ(reports.size(), 2) << r.out.toStdString() << r.err.toStdString();
    EXPECT_EQ(reports.value("bob.py").value("points").toDouble(), 2)
        << firstReason(reports.value("bob.py")).toStdString();
    EXPECT_EQ(reports.value("eve.py").value("points").toDouble(), 0);
    EXPECT_TRUE(firstReason(reports.value("eve.py")).contains(QStringLiteral("No module named 'bob'")))
        << firstReason(reports.value("eve.py")).toStdString();
    // The traceback names the student's file, not the temporary copy the worker loaded (a new name every run).
    EXPECT_TRUE(firstReason(reports.value("eve.py"))
                    .contains(QStringLiteral("File \"%1\", line 1").arg(QDir(dir.path()).filePath("eve.py"))))
        << firstReason(reports.value("eve.py")).toStdString();
}

#endif

}  // namespace
}  // namespace crawlerlab::testing

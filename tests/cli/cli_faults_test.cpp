// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli when things go wrong outside the program: a full disk under
// its output files (the old file stays, stderr says why, exit code 2), a
// learning run whose values diverge at γ = 1, and an agent plugin that breaks.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "cli_runner.h"
#include "tests/plugins/broken/fault_cases.h"

namespace crawlerlab::testing {
namespace {

// crawlerlab-cli on a disk that is full after 1 KB of any file (RLIMIT_FSIZE; SIGXFSZ ignored, so the write fails
// with EFBIG instead of killing the program); set in the child between fork and exec.
CliResult runCliOnAFullDisk(const QStringList& args) {
    QProcess p;
    p.setChildProcessModifier([] {
        signal(SIGXFSZ, SIG_IGN);
        const rlimit limit = {1024, 1024};
        setrlimit(RLIMIT_FSIZE, &limit);
    });
    return runCliIn(p, args);
}

QByteArray contentOf(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

TEST(CliFaults, ACsvOntoAFullDiskSaysWhyAndKeepsTheOldFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath("run.csv");
    ASSERT_EQ(runCli({"learn", "preset:flat", "--steps", "10", "--csv", path, "--quiet"}).exitCode, 0);
    const QByteArray old = contentOf(path);
    ASSERT_LT(old.size(), 1024);
    // 250 steps are about 6 KB of CSV.
    const auto r = runCliOnAFullDisk({"learn", "preset:flat", "--steps", "250", "--csv", path, "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QString("--csv %1: File too large").arg(path))) << r.err.toStdString();
    EXPECT_EQ(contentOf(path), old);
}

TEST(CliFaults, AWorldOntoAFullDiskSaysWhyAndKeepsTheOldFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath("table.world.json");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("{\"old\": true}\n");
    file.close();
    const auto r = runCliOnAFullDisk({"tabulate", "crawler:snow", "--out", path});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QString("%1: cannot write: File too large").arg(path))) << r.err.toStdString();
    EXPECT_EQ(contentOf(path), QByteArray("{\"old\": true}\n"));
}

TEST(CliFaults, LearningAtGammaOneOnFlatStopsAndSaysTheValuesDiverge) {
    const auto r = runCli(
        {"learn", "preset:flat", "--algorithm", "valueiteration", "--gamma", "1", "--steps", "100000", "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    // The step is named: the online values left their bound at γ = 1 there.
    EXPECT_TRUE(r.err.contains(QRegularExpression(QString::fromUtf8(
        "the run stopped: after step [0-9]+: values diverge: γ = 1 and a cycle with positive reward"))))
        << r.err.toStdString();
}

// Four moves of -1e38 to the terminal: finite values (-4e38 at the start, by hand) that a float cannot hold. That is
// no divergence (exit 3 would tell a student the values have no limit) but a world the program cannot compute.
TEST(CliFaults, ValuesPastTheFloatRangeAreAnOverflowAndARunTimeFailure) {
    QTemporaryDir dir;
    const QString path = dir.filePath("huge.world.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format":"crawlerlab.world","version":1,"rows":1,"cols":5,"map":["S...T"],
                "rewards":{"right":[[-1e38,-1e38,-1e38,-1e38,0]]}})");
    f.close();
    const auto r = runCli({"solve", path, "--gamma", "1"}, {"LANGUAGE=en"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.contains("overflow after")) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("the values left the float range")) << r.err.toStdString();
    // Infinite values have no greedy path: none is claimed (this world's path does end in a terminal).
    EXPECT_TRUE(r.out.contains("cycle from the start: none, the values are not finite numbers")) << r.out.toStdString();
    EXPECT_FALSE(r.out.contains("ends in a terminal")) << r.out.toStdString();
}

// Rewards of +-3e38 in a two-cell cycle: V = (3e38 - 0.9 * 3e38) / (1 - 0.81) = +-1.58e38 by hand, which `solve`
// finds, but the online learner's numbers (the rewards' range, 6e38) leave the float range: that is said in the
// planner's words, never as values turned NaN.
TEST(CliFaults, OnlineValueIterationPastTheFloatRangeSaysSoAsThePlannerDoes) {
    QTemporaryDir dir;
    const QString path = dir.filePath("cycle.world.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format":"crawlerlab.world","version":1,"rows":1,"cols":2,"map":["S."],
                "rewards":{"right":[[3e38,0]],"left":[[0,-3e38]]}})");
    f.close();
    const auto solved = runCli({"solve", path, "--gamma", "0.9", "--json"}, {"LANGUAGE=en"});
    ASSERT_EQ(solved.exitCode, 0) << solved.err.toStdString();
    EXPECT_NEAR(solved.json()["values"].toArray()[0].toArray()[0].toDouble(), 1.5789e38, 1e34);
    const auto r =
        runCli({"learn", path, "--gamma", "0.9", "--steps", "100", "--algorithm", "valueiteration"}, {"LANGUAGE=en"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("the values left the float range (±3.4e38): scale the rewards down"))
        << r.err.toStdString();
}

// The same words as the GUI's runner and an experiment give for this plugin (fault_cases.h); a fault before the
// first step refuses the run instead of stopping it. Never a crash or an abort: always exit code 1, a run-time
// failure.
TEST(CliFaults, AFaultyAgentStopsLearningWithTheMessageEveryFrontEndGives) {
    const QString plugin = QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR "/libcrawlerlab_test_faulty.so");
    for (const FaultCase& c : kFaultCases) {
        const auto r = runCli({"learn", "preset:flat", "--algorithm", plugin, "--set",
                               QString("fault=%1,after=%2").arg(c.name).arg(c.goodSteps), "--steps", "100", "--quiet"},
                              {"LANGUAGE=en"});
        EXPECT_EQ(r.exitCode, 1) << c.name;
        EXPECT_EQ(r.err.toStdString(),
                  std::string("crawlerlab-cli learn: ") + (c.atSetup ? "" : "the run stopped: ") + c.message + "\n");
    }
}

// A crash, an exit() or a call that never returns inside a plugin: the CLI's watching process names the plugin, the
// call and the step (the signal, the exit code, the time limit) and exits 1 — a failed run never looks like a
// success (exit(0) gave 0 before) and never dies without a word (139, 134) or hangs.
TEST(CliFaults, AnAgentThatCrashesExitsOrHangsIsNamedWithItsCallAndStep) {
    const QString plugin = QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR "/libcrawlerlab_test_faulty.so");
    for (const FaultCase& c : kProcessFaultCases) {
        const auto r = runCli({"learn", "preset:flat", "--algorithm", plugin, "--set",
                               QString("fault=%1,after=%2").arg(c.name).arg(c.goodSteps), "--steps", "100", "--quiet"},
                              {"LANGUAGE=en", "CRAWLERLAB_PLUGIN_TIMEOUT=1"});
        EXPECT_EQ(r.exitCode, 1) << c.name;
        EXPECT_EQ(r.err.toStdString(), std::string("crawlerlab-cli learn: the run stopped: ") + c.message + "\n");
    }
}

TEST(CliFaults, AnExperimentWhosePluginCrashesSaysWhichAndFailsWritingNothing) {
    QTemporaryDir dir;
    const QString file = dir.filePath("crash.experiment.json");
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"name": "crash", "steps": 100, "seeds": [4],
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "segfault", "after": 10}}})");
    f.close();
    // Without a desktop session's runtime folder (a server, CI), as Qt's warning about it would bury the line.
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("XDG_RUNTIME_DIR");
    env.insert("LANGUAGE", "en");
    env.insert("CRAWLERLAB_PLUGIN_PATH", CRAWLERLAB_TEST_PLUGIN_DIR);
    p.setProcessEnvironment(env);
    const auto r = runCliIn(p, {"experiment", file, "--out", dir.filePath("out"), "--quiet", "--size", "200x150"});
    EXPECT_EQ(r.exitCode, 1);
    // The run is named as a run that stopped is (its value, its seed), so that it can be run again alone.
    EXPECT_EQ(r.err.toStdString(), QString("crawlerlab-cli experiment: test-faulty, seed 4: the run stopped: %1\n")
                                       .arg(QString::fromUtf8(kProcessFaultCases[0].message))
                                       .toStdString());
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("out/summary.json")));
}

// An experiment answers Ctrl-C by writing the runs that finished (exit 130); a SIGINT a plugin raised itself is
// the plugin's fault, named as one (it was taken for the user's Ctrl-C).
TEST(CliFaults, AnExperimentWhosePluginRaisesSigintIsNotTakenForCtrlC) {
    QTemporaryDir dir;
    const QString file = dir.filePath("sigint.experiment.json");
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"name": "sigint", "steps": 100, "seeds": [4],
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "raise-sigint", "after": 10}}})");
    f.close();
    const auto r = runCli({"experiment", file, "--out", dir.filePath("out"), "--quiet"},
                          {"LANGUAGE=en", QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR)});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(
        r.err.contains("a plugin interrupted the command (signal 2, SIGINT) although no one pressed Ctrl-C; "
                       "the last call was "))
        << r.err.toStdString();
}

// A signal the CLI has no handler for (SIGXFSZ) that a plugin sends its process lands on whichever thread the
// kernel picks, in a call or not: either way a message, never a silent death (rc 153).
TEST(CliFaults, APluginThatSendsItsProcessAnUnhandledSignalIsReported) {
    const QString plugin = QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR "/libcrawlerlab_test_faulty.so");
    const auto r = runCli({"learn", "preset:flat", "--algorithm", plugin, "--set", "fault=kill-sigxfsz,after=5",
                           "--steps", "100", "--quiet"},
                          {"LANGUAGE=en"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.startsWith("crawlerlab-cli learn: the run stopped: ")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("(signal 25, SIGXFSZ)")) << r.err.toStdString();
}

TEST(CliFaults, APluginThatCrashesAsItIsLoadedIsNamedByItsFile) {
    const QString plugin = QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR "/libcrawlerlab_test_faulty.so");
    const auto r = runCli({"plugins"}, {"LANGUAGE=en", "CRAWLERLAB_TEST_FAULTY_CREATE=segfault",
                                        QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR)});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.endsWith(
        QString("crawlerlab-cli plugins: the plugin file %1 crashed in create() (signal 11, SIGSEGV) while it was "
                "loaded\n")
            .arg(plugin)))
        << r.err.toStdString();
}

TEST(CliFaults, AnExperimentWithAFaultyAgentNamesEachStoppedRunWithTheSameMessage) {
    QTemporaryDir dir;
    const QString file = dir.filePath("faulty.experiment.json");
    for (const FaultCase& c : kFaultCases) {
        QFile f(file);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QString(R"({"name": "faulty", "steps": 100, "seeds": [1, 2],
            "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
            "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "%1", "after": %2}}})")
                    .arg(c.name)
                    .arg(c.goodSteps)
                    .toUtf8());
        f.close();
        const auto r = runCli({"experiment", file, "--out", dir.filePath("out"), "--quiet", "--size", "200x150"},
                              {"LANGUAGE=en", QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR)});
        // Every run failed: the command fails too, a run-time failure. A plugin that fails at the start is found
        // while the experiment file is checked, before any run: a run-time failure too, as in `learn` (not 2, the
        // code of a mistake in the file).
        EXPECT_EQ(r.exitCode, 1) << c.name;
        if (c.atSetup) {
            // The last line (Qt may warn about its runtime folder before it).
            EXPECT_TRUE(r.err.endsWith(
                QString("crawlerlab-cli experiment: %1: algorithm: %2\n").arg(file, QString::fromUtf8(c.message))))
                << r.err.toStdString();
            continue;
        }
        for (int seed : {1, 2})
            EXPECT_TRUE(r.err.contains(QString("test-faulty, seed %1: the run stopped: %2\n").arg(seed).arg(c.message)))
                << r.err.toStdString();
    }
}

}  // namespace
}  // namespace crawlerlab::testing

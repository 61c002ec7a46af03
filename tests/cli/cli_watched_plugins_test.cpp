// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The CLI's watch over its plugins (app/cli/plugin_supervisor.h) beyond a crash inside a call: a plugin that
// crashes as the program ends, one that ignores Ctrl-C, one that leaves a process behind, and a mistyped limit.
#include <gtest/gtest.h>
#include <signal.h>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include "cli_runner.h"

namespace crawlerlab::testing {
namespace {

const QString kFaulty = QStringLiteral(CRAWLERLAB_TEST_PLUGIN_DIR "/libcrawlerlab_test_faulty.so");

#ifndef CRAWLERLAB_SANITIZED_BUILD
// A finished command keeps its result and exit code when a plugin on the plugin path crashes in its static
// destructor (it exited 139 after printing the whole result, and one plugin in a user's folder broke every
// command). Not in the sanitizer build, whose CLI runs the destructors on purpose: its leak check is at exit.
TEST(CliWatchedPlugins, APluginThatCrashesAtExitDoesNotUndoAFinishedCommand) {
    const auto r = runCli({"learn", "preset:flat", "--steps", "100", "--quiet"},
                          {"LANGUAGE=en", "CRAWLERLAB_TEST_FAULTY_EXIT=segfault",
                           QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR)});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("after 100 steps")) << r.out.toStdString();
}
#endif

// Ctrl-C (here SIGINT to the program) ends the command within a few seconds although the plugin ignores it:
// it once ran on until the plugin time limit and then exited 1 instead of by the signal.
TEST(CliWatchedPlugins, InterruptingAPluginThatIgnoresSignalsStillEndsTheCommand) {
    QProcess p;
    p.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
            {"learn", "preset:flat", "--algorithm", kFaulty, "--set", "fault=ignore-signals-and-hang,after=3",
             "--steps", "100", "--quiet"});
    ASSERT_TRUE(p.waitForStarted());
    QThread::msleep(1500);  // into the plugin's endless call (the limit is 300 s)
    ASSERT_EQ(p.state(), QProcess::Running);
    QElapsedTimer sinceInterrupt;
    sinceInterrupt.start();
    kill(static_cast<pid_t>(p.processId()), SIGINT);
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitStatus(), QProcess::CrashExit);  // ended by the signal, as a shell's Ctrl-C expects
    EXPECT_LT(sinceInterrupt.elapsed(), 20000);
}

// A process a plugin forked and left sleeping ends with the command instead of living on as an orphan.
TEST(CliWatchedPlugins, AProcessAPluginLeftBehindEndsWithTheCommand) {
    QTemporaryDir dir;
    const QString pidFile = dir.filePath("pid");
    const auto r = runCli({"learn", "preset:flat", "--algorithm", kFaulty, "--set", "fault=fork-and-sleep,after=2",
                           "--steps", "20", "--quiet"},
                          {QStringLiteral("CRAWLERLAB_TEST_FAULTY_PIDFILE=") + pidFile});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(pidFile);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const pid_t left = static_cast<pid_t>(f.readAll().trimmed().toInt());
    ASSERT_GT(left, 0);
    EXPECT_NE(kill(left, 0), 0) << "process " << left << " outlived the command";
    if (kill(left, 0) == 0) kill(left, SIGKILL);
}

TEST(CliWatchedPlugins, AMistypedTimeLimitIsAUsageError) {
    for (const char* value : {"abc", "0", "-1", "1.5", " 5", "05", "86401"}) {
        const auto r = runCli({"learn", "preset:flat", "--steps", "10", "--quiet"},
                              {"LANGUAGE=en", QStringLiteral("CRAWLERLAB_PLUGIN_TIMEOUT=") + value});
        EXPECT_EQ(r.exitCode, 2) << value;
        EXPECT_TRUE(r.err.contains("CRAWLERLAB_PLUGIN_TIMEOUT")) << value << ": " << r.err.toStdString();
    }
    EXPECT_EQ(
        runCli({"learn", "preset:flat", "--steps", "10", "--quiet"}, {"CRAWLERLAB_PLUGIN_TIMEOUT=86400"}).exitCode, 0);
}

// A thread the plugin started crashes after the call that started it returned: no call is blamed for it (it was
// reported as a crash in a later act()), but the last call is named.
TEST(CliWatchedPlugins, ACrashInAPluginsThreadAfterItsCallReturnedIsReportedAsOutsideACall) {
    const auto r = runCli({"learn", "preset:flat", "--algorithm", kFaulty, "--set",
                           "fault=crash-in-a-thread-later,after=2", "--steps", "1000000000", "--quiet"},
                          {"LANGUAGE=en"});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(") outside a plugin call; the last call was ")) << r.err.toStdString();
#ifndef CRAWLERLAB_SANITIZED_BUILD  // there the sanitizer's report of the SIGSEGV ends in abort()
    EXPECT_TRUE(r.err.contains("the process crashed (signal 11, SIGSEGV) outside")) << r.err.toStdString();
#endif
    EXPECT_FALSE(r.err.contains("crashed in act()")) << r.err.toStdString();
}

// A plugin id with a line break and an escape sequence: the message naming it stays one line, whether the run
// stopped it (the throw) or the watching process did (the crash). It was split over two lines.
TEST(CliWatchedPlugins, APluginIdWithControlCharactersStaysOnTheLineThatNamesIt) {
    const QString plugin = QStringLiteral(CRAWLERLAB_ODD_PLUGIN_DIR "/libcrawlerlab_test_control_id.so");
    for (const char* fault : {"throw", "segfault"}) {
        const auto r = runCli({"learn", "preset:flat", "--algorithm", plugin, "--set", QString("fault=") + fault,
                               "--steps", "100", "--quiet"},
                              {"LANGUAGE=en"});
        EXPECT_EQ(r.exitCode, 1) << fault;
        EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
        EXPECT_TRUE(r.err.contains("after step 2: the agent test-\\x0asplit\\x1b[31m ")) << r.err.toStdString();
    }
}

}  // namespace
}  // namespace crawlerlab::testing

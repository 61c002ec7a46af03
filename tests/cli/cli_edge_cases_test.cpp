// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The edges of the conventions (docs/cli.md): two results for one standard output, a render that would fill the
// disk, a folder a failed write leaves behind, a file name with a line break, `--` before the names, and
// crawlerlab-vcrawler's --report on its own standard output.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <csignal>

#include "cli_runner.h"

using namespace crawlerlab::testing;

namespace {

CliResult runProgram(const QString& program, const QStringList& args, QProcess& p) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("LANGUAGE", "en");
    p.setProcessEnvironment(env);
    return runProgramIn(p, program, args);
}

CliResult runCliHere(const QStringList& args) {
    QProcess p;
    return runProgram(QStringLiteral("crawlerlab-cli"), args, p);
}

}  // namespace

// learn's CSV and its JSON one after the other on standard output could not be taken apart: a usage error, as
// grade's two `-` outputs are.
TEST(CliEdgeCases, TwoResultsForOneStandardOutputAreAUsageError) {
    const CliResult r = runCliHere({"learn", "preset:flat", "--steps", "3", "--csv", "-", "--json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli learn: --csv - and --json: only one of them can be standard output\n");
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
}

// --steps 100000 wrote PNGs until the disk was full: more than 6000 frames is refused before any is drawn.
TEST(CliEdgeCases, RenderWritesAtMostSixThousandFrames) {
    QTemporaryDir dir;
    const CliResult r = runCliHere({"render", "crawler:carpet", "--steps", "1501", "--frames", dir.filePath("f")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(
        r.err.contains("crawlerlab-cli render: --frames: 1501 steps of 4 frames are 6004 frames, more "
                       "than the 6000 it writes at most"))
        << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("f")));
}

// A disk that takes no file (RLIMIT_FSIZE 0, SIGXFSZ ignored: writes fail with EFBIG): the command fails and the
// folders it made for the frames are gone again; a folder that was there stays.
TEST(CliEdgeCases, FramesThatCannotBeWrittenLeaveNoFolderBehind) {
    QTemporaryDir dir;
    QProcess p;
    p.setChildProcessModifier([] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit none = {0, 0};
        setrlimit(RLIMIT_FSIZE, &none);
    });
    const CliResult r = runProgram(
        "crawlerlab-cli", {"render", "crawler:carpet", "--steps", "1", "--frames", dir.filePath("new/frames")}, p);
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("new"))) << r.err.toStdString();
    EXPECT_TRUE(QDir(dir.path()).exists());
}

// An experiment file that names a plugin there is none of fails after --out was made (it is made first, so that a
// folder that cannot be made fails before the runs): the folder it made is taken back.
TEST(CliEdgeCases, AnExperimentThatFailsBeforeWritingLeavesNoFolderBehind) {
    QTemporaryDir dir;
    const QString file = dir.filePath("nosuch.experiment.json");
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"name": "nosuch", "steps": 10, "seeds": [1],
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "no-such-algorithm"}})");
    f.close();
    const CliResult r = runCli({"experiment", file, "--out", dir.filePath("new/out"), "--quiet"});
    EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("no-such-algorithm")) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("new"))) << r.err.toStdString();
}

// A line break in a file name is written as \x0a, as every other control character: the error stays one line.
// `--` ends the options, as in every Unix program.
TEST(CliEdgeCases, ANameWithALineBreakStaysOnItsLineAndDoubleDashEndsTheOptions) {
    const CliResult r = runCliHere({"solve", "no\nsuch.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith("crawlerlab-cli solve: no\\x0asuch.json")) << r.err.toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
    const CliResult dashed = runCliHere({"solve", "--", "preset:flat"});
    EXPECT_EQ(dashed.exitCode, 0) << dashed.err.toStdString();
    EXPECT_EQ(dashed.out, runCliHere({"solve", "preset:flat"}).out);
}

// crawlerlab-vcrawler's --report is its standard output alone (simavr's "Loaded ... .text" went there first), and
// a report that cannot be written is a failure.
TEST(CliEdgeCases, TheVirtualRobotsReportIsItsWholeOutputAndAFailureWhenLost) {
    QTemporaryDir dir;
    const QStringList args = {"--pty", dir.filePath("tty"), "--seconds", "0.2", "--speed", "max", "--report"};
    QProcess p;
    const CliResult r = runProgram("crawlerlab-vcrawler", args, p);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.startsWith("simulated 0.2")) << r.out.toStdString();
    EXPECT_FALSE(r.out.contains("Loaded")) << r.out.toStdString();
    EXPECT_FALSE(r.err.contains("Loaded")) << r.err.toStdString();
    // simavr's own level still holds: its notes on timers and the UART stay out of stderr.
    EXPECT_FALSE(r.err.contains("TIMER:")) << r.err.toStdString();
    QProcess full;
    full.setStandardOutputFile(QStringLiteral("/dev/full"));
    const CliResult lost = runProgram("crawlerlab-vcrawler", args, full);
    EXPECT_EQ(lost.exitCode, 1);
    EXPECT_TRUE(lost.err.endsWith("crawlerlab-vcrawler: cannot write standard output: No space left on device\n"))
        << lost.err.toStdString();
}

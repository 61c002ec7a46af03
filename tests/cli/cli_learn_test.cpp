// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <csignal>

#include "cli_runner.h"

using crawlerlab::testing::CliResult;
using crawlerlab::testing::runCli;
using crawlerlab::testing::runCliIn;

namespace {
// `learn ... --csv -` with standard output a pipe whose reader is gone (`| head -1` that has its line), SIGPIPE
// as the shell left it: at its default, or ignored (`trap '' PIPE`).
CliResult learnIntoAClosedPipe(bool ignoreSigpipe, QProcess& p) {
    int ends[2];
    if (pipe(ends) != 0) return {};
    ::close(ends[0]);
    const int writeEnd = ends[1];
    p.setChildProcessModifier([writeEnd, ignoreSigpipe] {
        dup2(writeEnd, STDOUT_FILENO);
        std::signal(SIGPIPE, ignoreSigpipe ? SIG_IGN : SIG_DFL);
    });
    const CliResult r = runCliIn(p, {"learn", "preset:cliff", "--steps", "2000000", "--csv", "-"});
    ::close(writeEnd);
    return r;
}
}  // namespace

TEST(CliLearn, OnlineValueIterationLearnsTheOptimalFlatGait) {
    const auto r = runCli({"learn", "crawler:flat", "--algorithm", "valueiteration", "--gamma", "0.95", "--epsilon",
                           "0.1", "--steps", "3000", "--seed", "3", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_NEAR(r.json()["cycle"].toObject()["average_reward"].toDouble(), 0.4, 1e-6);
    EXPECT_EQ(r.json()["steps"].toInt(), 3000);
}

TEST(CliLearn, PrintsProgressAndTheLearnedCycle) {
    const auto r = runCli({"learn", "preset:flat", "--gamma", "0.95", "--steps", "2000", "--seed", "3"});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.count("step "), 10) << "a progress line every tenth of the run";
    EXPECT_TRUE(r.out.contains("learned cycle: 10 steps, average reward 0.4000")) << r.out.toStdString();
}

TEST(CliLearn, SameSeedGivesTheSameRunAndAnotherSeedAnother) {
    const QStringList args = {"learn", "preset:flat", "--steps", "300", "--json", "--seed"};
    const auto a = runCli(args + QStringList{"5"}), b = runCli(args + QStringList{"5"}),
               c = runCli(args + QStringList{"6"});
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out, c.out);
}

TEST(CliLearn, QLearningReachesTheCliffGoalByTheShortestPath) {
    const auto r = runCli({"learn", "preset:cliff", "--algorithm", "qlearning", "--episodes", "500", "--alpha", "0.5",
                           "--gamma", "1", "--epsilon", "0.1", "--seed", "1", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["episodes"].toInt(), 500);
    // Follow the greedy policy from the start (3,0): Q-learning learns the edge path of 13 moves.
    const QJsonArray policy = r.json()["policy"].toArray();
    int row = 3, col = 0, moves = 0;
    while (!(row == 3 && col == 11) && moves < 100) {
        const QString a = policy[row].toArray()[col].toString();
        row += a == "up" ? -1 : a == "down" ? 1 : 0;
        col += a == "left" ? -1 : a == "right" ? 1 : 0;
        ASSERT_FALSE(row == 3 && col > 0 && col < 11) << "fell off the cliff";
        ++moves;
    }
    EXPECT_EQ(moves, 13);
}

TEST(CliLearn, CsvHasOneRowPerStepWithRunningTotals) {
    QTemporaryDir dir;
    const QString path = dir.filePath("run.csv");
    const auto r = runCli({"learn", "preset:flat", "--steps", "250", "--csv", path, "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).trimmed().split('\n');
    ASSERT_EQ(lines.size(), 251);
    EXPECT_EQ(lines[0], "step,row,col,action,reward,cumulative_reward,moving_average,epsilon,residual");
    double cumulative = 0;
    for (int i = 1; i < lines.size(); ++i) {
        const QStringList f = lines[i].split(',');
        ASSERT_EQ(f.size(), 9);
        EXPECT_EQ(f[0].toInt(), i);
        cumulative += f[4].toDouble();
        EXPECT_NEAR(f[5].toDouble(), cumulative, 1e-6);
    }
}

TEST(CliLearn, SarsaRunsOnAnEpisodicWorld) {
    const auto r = runCli({"learn", "preset:windy", "--algorithm", "sarsa", "--episodes", "200", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["episodes"].toInt(), 200);
}

// A reader that went away stops the run at its first progress line instead of after every step (20 million steps
// into `| head -1` once ran for minutes before failing).
TEST(CliLearn, AClosedOutputPipeStopsTheRunAtItsFirstProgressLine) {
    QProcess byDefault;
    const CliResult r = learnIntoAClosedPipe(false, byDefault);
    EXPECT_EQ(byDefault.exitStatus(), QProcess::CrashExit) << "ended by SIGPIPE, as `| head` expects";
    EXPECT_EQ(r.err.count("step "), 0) << r.err.toStdString();

    QProcess ignoring;
    const CliResult i = learnIntoAClosedPipe(true, ignoring);
    EXPECT_EQ(i.exitCode, 1);
    EXPECT_EQ(i.err.toStdString(), "crawlerlab-cli: cannot write standard output: Broken pipe\n");
}

// `learn --csv - | head -1`: the rows go out as the run goes on, so the reader gets its line at the first chunk
// and its leaving ends the run at once (the CSV was written only at the end: head waited for the whole run).
TEST(CliLearn, AReaderThatLeavesAfterTheFirstLineEndsTheRunAtTheFirstChunk) {
    int ends[2];
    ASSERT_EQ(pipe2(ends, O_CLOEXEC), 0);  // the child keeps only its standard output, not the read end
    const int writeEnd = ends[1];
    QProcess p;
    p.setChildProcessModifier([writeEnd] {
        dup2(writeEnd, STDOUT_FILENO);
        std::signal(SIGPIPE, SIG_DFL);
    });
    p.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
            {"learn", "preset:cliff", "--steps", "2000000", "--csv", "-"});
    ASSERT_TRUE(p.waitForStarted());
    ::close(writeEnd);
    char first[64];
    const ssize_t got = ::read(ends[0], first, sizeof first);
    ::close(ends[0]);
    ASSERT_GT(got, 0);
    EXPECT_TRUE(QByteArray(first, static_cast<int>(got)).startsWith("step,row,col,action"));
    ASSERT_TRUE(p.waitForFinished(120000));
    EXPECT_EQ(p.exitStatus(), QProcess::CrashExit) << "ended by SIGPIPE, as `| head` expects";
    EXPECT_LE(QString::fromUtf8(p.readAllStandardError()).count("step "), 1) << "a progress line at the most";
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QTemporaryDir>

#include "cli_runner.h"

using crawlerlab::testing::runCli;

TEST(CliSolve, FlatAtGamma095PrintsTheTenStepCycleWithAverage04) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "0.95", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject cycle = r.json()["cycle"].toObject();
    EXPECT_EQ(cycle["states"].toArray().size(), 10);
    EXPECT_EQ(cycle["actions"].toArray().size(), 10);
    EXPECT_NEAR(cycle["average_reward"].toDouble(), 0.4, 1e-6);
    EXPECT_EQ(r.json()["stop"].toString(), "converged");
}

TEST(CliSolve, FlatAtGamma09PrintsTheSuboptimalEightStepCycle) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "0.9", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject cycle = r.json()["cycle"].toObject();
    EXPECT_EQ(cycle["states"].toArray().size(), 8);
    EXPECT_NEAR(cycle["average_reward"].toDouble(), 0.375, 1e-6);
}

TEST(CliSolve, InPlaceSweepsGiveTheSameCycle) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "0.95", "--sweep", "inplace", "--json"});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_NEAR(r.json()["cycle"].toObject()["average_reward"].toDouble(), 0.4, 1e-6);
}

TEST(CliSolve, Sutton35MatchesFigure35OptimalValues) {
    const auto r = runCli({"solve", "preset:sutton-3.5", "--gamma", "0.9", "--json"});
    ASSERT_EQ(r.exitCode, 0);
    const QJsonArray values = r.json()["values"].toArray();
    const double top[] = {22.0, 24.4, 22.0, 19.4, 17.5};
    const double bottom[] = {14.4, 16.0, 14.4, 13.0, 11.7};
    for (int c = 0; c < 5; ++c) {
        EXPECT_NEAR(values[0].toArray()[c].toDouble(), top[c], 0.05);
        EXPECT_NEAR(values[4].toArray()[c].toDouble(), bottom[c], 0.05);
    }
}

TEST(CliEvaluate, Sutton35RandomPolicyMatchesFigure32) {
    const auto r = runCli({"evaluate", "preset:sutton-3.5", "--gamma", "0.9", "--json"});
    ASSERT_EQ(r.exitCode, 0);
    const QJsonArray top = r.json()["values"].toArray()[0].toArray();
    const double expected[] = {3.3, 8.8, 4.4, 5.3, 1.5};
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(top[c].toDouble(), expected[c], 0.05);
}

TEST(CliEvaluate, APolicyWrittenBySolveEvaluatesToItsOwnValues) {
    QTemporaryDir dir;
    const auto solved = runCli({"solve", "preset:flat", "--gamma", "0.95", "--theta", "1e-6", "--json"});
    ASSERT_EQ(solved.exitCode, 0);
    QFile f(dir.filePath("policy.json"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(solved.out.toUtf8());
    f.close();
    const auto evaluated =
        runCli({"evaluate", "preset:flat", "--gamma", "0.95", "--theta", "1e-6", "--policy", f.fileName(), "--json"});
    ASSERT_EQ(evaluated.exitCode, 0) << evaluated.err.toStdString();
    // The optimal policy's value is the optimal value (a second method for V*).
    const QJsonArray a = solved.json()["values"].toArray(), b = evaluated.json()["values"].toArray();
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) EXPECT_NEAR(a[r].toArray()[c].toDouble(), b[r].toArray()[c].toDouble(), 1e-3);
}

TEST(CliSolve, GammaOneOnFlatReportsDivergingAndExitsWithCode3) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "1", "--json"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(r.json()["stop"].toString(), "diverging");
}

TEST(CliSolve, BadOptionsAndFilesExitNonZeroWithOneLineReasons) {
    struct Case {
        QStringList args;
        QString expected;
    };
    const Case cases[] = {
        {{"solve", "preset:flat", "--gamma", "abc"}, "--gamma: expected a number"},
        {{"solve", "preset:flat", "--gamma", "1.5"}, "out of range"},
        {{"solve", "preset:flat", "--sweep", "sideways"}, "expected sync or inplace"},
        {{"solve", "preset:flat", "--frobnicate"}, "unknown option --frobnicate"},
        {{"solve"}, "expected exactly one WORLD"},
        {{"solve", "preset:nowhere"}, "nowhere"},
        {{"solve", "/no/such/file.world.json"}, "/no/such/file.world.json"},
        {{"solve", "preset:flat", "--gamma"}, "needs a value"},
        {{"fly"}, "unknown command"},
        {{"learn", "preset:flat", "--algorithm", "magic"}, "unknown algorithm"},
        {{"learn", "preset:flat", "--steps", "10", "--episodes", "3"}, "not both"},
    };
    for (const Case& c : cases) {
        const auto r = runCli(c.args);
        EXPECT_NE(r.exitCode, 0) << c.args.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains(c.expected)) << c.args.join(' ').toStdString() << " -> " << r.err.toStdString();
        EXPECT_EQ(r.err.trimmed().count('\n'), 0) << "one line: " << r.err.toStdString();
    }
}

// The usage text, each command's --help and the "unknown command" message come from one table: every command
// the CLI runs is in all three.
TEST(CliCommands, EveryCommandIsInTheUsageInItsOwnHelpAndInTheUnknownCommandMessage) {
    const QStringList commands = {"solve", "evaluate", "learn", "plugins", "render", "tabulate", "experiment", "robot"};
    const auto usage = runCli({"--help"});
    EXPECT_EQ(usage.exitCode, 0);
    const auto unknown = runCli({"fly"});
    EXPECT_EQ(unknown.exitCode, 2);
    for (const QString& command : commands) {
        EXPECT_TRUE(usage.out.contains("crawlerlab-cli " + command + " ")) << command.toStdString();
        EXPECT_TRUE(unknown.err.contains(command)) << command.toStdString() << ": " << unknown.err.toStdString();
        const auto help = runCli({command, "--help"});
        EXPECT_EQ(help.exitCode, 0) << command.toStdString() << ": " << help.err.toStdString();
        EXPECT_TRUE(help.out.startsWith("usage: crawlerlab-cli " + command + " ")) << help.out.toStdString();
        // The options' lines line up under the first one.
        for (const QString& line : help.out.split('\n', Qt::SkipEmptyParts).mid(1))
            EXPECT_TRUE(line.startsWith(QString(QString("usage: crawlerlab-cli " + command + " ").size(), ' ')))
                << line.toStdString();
    }
}

// Help is text only: it needs no display even for the commands that draw (render, experiment), `help COMMAND`
// is the command's own help, and an option that lost its value says so.
TEST(CliCommands, HelpNeedsNoDisplayAndHelpCommandIsTheCommandsHelp) {
    for (const QString& command : {QStringLiteral("render"), QStringLiteral("experiment")}) {
        const auto help = runCli({command, "--help"}, {"QT_QPA_PLATFORM=xcb", "DISPLAY=:4711"});
        EXPECT_EQ(help.exitCode, 0) << command.toStdString() << ": " << help.err.toStdString();
        EXPECT_TRUE(help.out.startsWith("usage: crawlerlab-cli " + command + " ")) << help.out.toStdString();
        EXPECT_EQ(runCli({"help", command}).out, runCli({command, "--help"}).out) << command.toStdString();
    }
    const auto language = runCli({"solve", "preset:flat", "--language"});
    EXPECT_EQ(language.exitCode, 2);
    EXPECT_TRUE(language.err.contains("--language needs a language")) << language.err.toStdString();
    const auto missing = runCli({"learn", "preset:flat", "--algorithm", "/no/such/plugin.so"});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(missing.err.contains("/no/such/plugin.so: no such file")) << missing.err.toStdString();
}

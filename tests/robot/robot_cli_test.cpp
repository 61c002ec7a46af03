// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// End to end: crawlerlab-cli robot talks to crawlerlab-vcrawler over a
// pseudo-terminal exactly as to the robot's radio. Timeouts are generous: the
// machine running the tests may be loaded, and the virtual crawler shares it.
#include <gtest/gtest.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include "tests/cli/cli_runner.h"
#include "tests/robot/virtual_crawler_process.h"

namespace crawlerlab::testing {
namespace {

CliResult robot(const QString& port, const QStringList& args, const QStringList& link = {"--timeout", "400"}) {
    return runCli(QStringList{"robot", "--port", port} + link + args);
}

QJsonObject tablesWithRewards(int salt) {
    QJsonArray rewards, values;
    for (int i = 0; i < 100; ++i) rewards.append(i * 13 - 400 + salt);
    for (int i = 0; i < 25; ++i) values.append((i * 977 - 9000 + salt) / 64.0);  // exact in Q16.16
    return {{"rewards", rewards}, {"values", values}};
}

void writeJson(const QString& path, const QJsonObject& o) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(o).toJson());
}

TEST(RobotCli, EveryCommandAgainstTheVirtualCrawler) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    const QString port = crawler.port;
    CliResult r = robot(port, {"hello", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["rows"].toInt(), 5);
    EXPECT_TRUE(r.err.contains("link: frames good")) << r.err.toStdString();
    r = robot(port, {"set", "gamma", "0.8", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["gamma_q15"].toInt(), 26214);
    r = robot(port, {"set", "epsilon", "0.2", "--json"});
    EXPECT_EQ(r.json()["epsilon_q15"].toInt(), 6554);
    r = robot(port, {"set", "alpha", "0.5", "--json"});
    EXPECT_EQ(r.json()["alpha_q15"].toInt(), 16384);
    r = robot(port, {"set", "algorithm", "qlearning", "--json"});
    EXPECT_EQ(r.json()["algorithm"].toString(), "qlearning");
    r = robot(port, {"set", "algorithm", "value-iteration"});
    EXPECT_EQ(r.exitCode, 0);
    // The exploration rule: the counter rule after a reset, the paper's epsilon-greedy when asked for.
    EXPECT_EQ(robot(port, {"status", "--json"}).json()["exploration"].toString(), "counter");
    EXPECT_EQ(robot(port, {"set", "exploration", "epsilon-greedy"}).exitCode, 0);
    EXPECT_EQ(robot(port, {"status", "--json"}).json()["exploration"].toString(), "epsilon-greedy");
    EXPECT_EQ(robot(port, {"set", "exploration", "counter"}).exitCode, 0);
    EXPECT_EQ(robot(port, {"status", "--json"}).json()["exploration"].toString(), "counter");
    EXPECT_EQ(robot(port, {"set", "seed", "4294967295"}).exitCode, 0);
    for (const char* bad : {"softmax", ""}) EXPECT_EQ(robot(port, {"set", "exploration", bad}).exitCode, 2) << bad;
    for (const char* bad : {"-1", "4294967296", "x", "1.5"})
        EXPECT_EQ(robot(port, {"set", "seed", bad}).exitCode, 2) << bad;
    EXPECT_EQ(robot(port, {"start"}).exitCode, 0);
    r = robot(port, {"monitor", "--seconds", "1.5"});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_GE(r.out.count("\nstep ") + (r.out.startsWith("step ") ? 1 : 0), 3) << r.out.toStdString();
    EXPECT_EQ(robot(port, {"stop"}).exitCode, 0);
    r = robot(port, {"status", "--json"});
    EXPECT_FALSE(r.json()["walking"].toBool());
    EXPECT_GT(r.json()["steps"].toInt(), 0);
    EXPECT_EQ(robot(port, {"reset-counter"}).exitCode, 0);
    r = robot(port, {"counter", "--json"});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_LT(std::abs(r.json()["counter"].toInt()), 40);  // the last move may still end after the reset
    // get prints the tables; put then get gives back exactly what was sent.
    r = robot(port, {"get"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains("V\n"));
    const QString file = crawler.dir.filePath("tables.json");
    writeJson(file, tablesWithRewards(3));
    ASSERT_EQ(robot(port, {"put", file}).exitCode, 0);
    const QString back = crawler.dir.filePath("back.json");
    r = robot(port, {"get", "--out", back, "--json"});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.json()["rewards"].toArray(), tablesWithRewards(3)["rewards"].toArray());
    EXPECT_EQ(r.json()["values"].toArray(), tablesWithRewards(3)["values"].toArray());
    EXPECT_TRUE(QFileInfo::exists(back));
    EXPECT_EQ(robot(port, {"put", back}).exitCode, 0);  // what get wrote, put takes
    // A bad value is a usage error, not a robot error.
    EXPECT_EQ(robot(port, {"set", "gamma", "2"}).exitCode, 2);
}

TEST(RobotCli, OnANoisyRadioEveryCommandCompletesAndTheStatisticsShowTheLosses) {
    VirtualCrawler crawler({"--speed", "max", "--drop", "0.01", "--corrupt", "0.01", "--seed", "3"});
    ASSERT_TRUE(crawler.start());
    // Each loss costs a timeout, so this one is short; at full speed the virtual crawler answers far within it.
    const QStringList link{"--timeout", "200", "--retries", "30"};
    const QString file = crawler.dir.filePath("tables.json");
    writeJson(file, tablesWithRewards(-7));
    double bad = 0, retried = 0;
    CliResult r = robot(crawler.port, {"put", file, "--json"}, link);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    bad += r.json()["link"].toObject()["frames_bad"].toDouble();
    retried += r.json()["link"].toObject()["frames_retried"].toDouble();
    r = robot(crawler.port, {"get", "--json"}, link);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["rewards"].toArray(), tablesWithRewards(-7)["rewards"].toArray());
    EXPECT_EQ(r.json()["values"].toArray(), tablesWithRewards(-7)["values"].toArray());
    bad += r.json()["link"].toObject()["frames_bad"].toDouble();
    retried += r.json()["link"].toObject()["frames_retried"].toDouble();
    r = robot(crawler.port, {"set", "gamma", "0.7", "--json"}, link);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["gamma_q15"].toInt(), 22938);
    for (const char* c : {"hello", "start", "stop", "counter", "reset-counter"})
        EXPECT_EQ(robot(crawler.port, {c}, link).exitCode, 0) << c;
    EXPECT_GT(bad, 0);
    EXPECT_GT(retried, 0);
}

TEST(RobotCli, KillingTheVirtualCrawlerMidTransferSaysDisconnected) {
    // A tenth of real time stretches the upload to seconds, so the kill lands inside it.
    VirtualCrawler crawler({"--speed", "0.1"});
    ASSERT_TRUE(crawler.start());
    const QString file = crawler.dir.filePath("tables.json");
    writeJson(file, tablesWithRewards(1));
    QProcess cli;
    cli.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
              {"robot", "--port", crawler.port, "--timeout", "1000", "put", file});
    ASSERT_TRUE(cli.waitForStarted(10000));
    ASSERT_FALSE(cli.waitForFinished(1000)) << "the upload ended before the kill";
    crawler.stop();
    QElapsedTimer t;
    t.start();
    ASSERT_TRUE(cli.waitForFinished(40000)) << "the CLI hangs";
    EXPECT_EQ(cli.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(cli.exitCode(), 1);
    const QString err = QString::fromUtf8(cli.readAllStandardError());
    EXPECT_TRUE(err.contains("disconnected")) << err.toStdString();
    std::printf("disconnected reported %.1f s after the kill\n", t.elapsed() / 1000.0);
}

}  // namespace
}  // namespace crawlerlab::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// End to end: crawlerlab-cli robot talks to crawlerlab-vcrawler over a
// pseudo-terminal exactly as to the robot's radio. Timeouts are generous: the
// machine running the tests may be loaded, and the virtual crawler shares it.
#include <gtest/gtest.h>
#include <signal.h>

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
    // `-`: get writes the tables to standard output and its report to standard error; put reads standard input.
    r = robot(port, {"get", "--out", "-"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile written(back);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    EXPECT_EQ(r.out.toUtf8(), written.readAll());
    EXPECT_TRUE(r.err.contains("V\n")) << r.err.toStdString();
    QProcess piped;
    r = runProgramIn(piped, "crawlerlab-cli", {"robot", "--port", port, "--timeout", "400", "put", "-"},
                     QJsonDocument(tablesWithRewards(5)).toJson());
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(robot(port, {"get", "--json"}).json()["rewards"].toArray(), tablesWithRewards(5)["rewards"].toArray());
    // A bad value is a usage error, not a robot error.
    EXPECT_EQ(robot(port, {"set", "gamma", "2"}).exitCode, 2);
}

TEST(RobotCli, TheLabTwinAnswersAsTheLabRobotAndShowsItsServos) {
    VirtualCrawler crawler({"--robot", "lab", "--speed", "max"});
    ASSERT_TRUE(crawler.start());
    const QString port = crawler.port;
    CliResult r = robot(port, {"hello", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["robot_kind"].toString(), "lab");
    EXPECT_EQ(r.json()["capabilities"].toInt() & 0x0040, 0x0040) << "the servo bus";
    EXPECT_EQ(robot(port, {"start"}).exitCode, 0);
    r = robot(port, {"monitor", "--seconds", "1.5"});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_GE(r.out.count("\nstep ") + (r.out.startsWith("step ") ? 1 : 0), 3) << r.out.toStdString();
    EXPECT_EQ(robot(port, {"stop"}).exitCode, 0);
    r = robot(port, {"get", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["rewards"].toArray().size(), 100);
    r = robot(port, {"servos", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray servos = r.json()["servos"].toArray();
    ASSERT_EQ(servos.size(), 2);
    for (const QJsonValue& v : servos) {
        const QJsonObject s = v.toObject();
        EXPECT_TRUE(s["answering"].toBool());
        // The AX-12's data: 9 to 12 V, 0 to 300 degrees; a servo that has just walked is above freezing.
        EXPECT_GE(s["volts"].toDouble(), 9.0);
        EXPECT_LE(s["volts"].toDouble(), 12.0);
        EXPECT_GE(s["degrees"].toDouble(), 0.0);
        EXPECT_LE(s["degrees"].toDouble(), 300.0);
        EXPECT_GT(s["celsius"].toInt(), 0);
    }
    EXPECT_EQ(servos[0].toObject()["name"].toString(), "arm");
    EXPECT_EQ(servos[1].toObject()["name"].toString(), "hand");
    EXPECT_EQ(r.json()["faults"].toInt(), 0);
    r = robot(port, {"servos"});
    EXPECT_TRUE(r.out.contains("arm (ID 1)")) << r.out.toStdString();
}

TEST(RobotCli, ThePrototypeHasNoServosToShow) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    const CliResult r = robot(crawler.port, {"servos"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("no servo bus")) << r.err.toStdString();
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
    ASSERT_TRUE(crawler.stop());
    QElapsedTimer t;
    t.start();
    ASSERT_TRUE(cli.waitForFinished(40000)) << "the CLI hangs";
    EXPECT_EQ(cli.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(cli.exitCode(), 1);
    const QString err = QString::fromUtf8(cli.readAllStandardError());
    EXPECT_TRUE(err.contains("disconnected")) << err.toStdString();
    std::printf("disconnected reported %.1f s after the kill\n", t.elapsed() / 1000.0);
}

// Linux gives a freed pseudo-terminal's number to the next program that asks for one: a link left behind by a
// killed crawler leads to the next crawler (another test's, beside this one), which answers for the dead robot.
// The killed crawler's port goes with it, so a host reconnecting on that path finds nothing.
TEST(RobotCli, AKilledVirtualCrawlersPortVanishesAndLeadsToNoOtherRobot) {
    VirtualCrawler dead({"--speed", "max"});
    ASSERT_TRUE(dead.start());
    dead.process.kill();  // SIGKILL: the crawler itself cannot clean up
    ASSERT_TRUE(dead.process.waitForFinished(10000));
    VirtualCrawler next({"--speed", "max"});
    ASSERT_TRUE(next.start());
    QElapsedTimer t;
    t.start();
    while (VirtualCrawler::present(dead.port) && t.elapsed() < 10000) QThread::msleep(5);
    EXPECT_FALSE(VirtualCrawler::present(dead.port))
        << "-> " << QFileInfo(dead.port).symLinkTarget().toStdString() << ", the next crawler is at "
        << QFileInfo(next.port).symLinkTarget().toStdString();
    const CliResult r = robot(dead.port, {"hello"});
    EXPECT_EQ(r.exitCode, 1) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("cannot open")) << r.err.toStdString();
    EXPECT_EQ(robot(next.port, {"hello"}).exitCode, 0);
}

// Ctrl-C ends `monitor` as --seconds does: the robot's telemetry is switched off on the way out, or every later
// session would read its step reports among the replies.
TEST(RobotCli, MonitorStoppedByCtrlCSwitchesTheTelemetryOff) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    ASSERT_EQ(robot(crawler.port, {"start"}).exitCode, 0);
    QProcess monitor;
    monitor.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
                  {"robot", "--port", crawler.port, "--timeout", "400", "monitor", "--seconds", "60"});
    ASSERT_TRUE(monitor.waitForStarted(10000));
    QElapsedTimer t;
    t.start();
    while (!monitor.canReadLine() && t.elapsed() < 20000) monitor.waitForReadyRead(100);
    ASSERT_TRUE(monitor.readLine().startsWith("step ")) << "no telemetry before the interrupt";
    ::kill(static_cast<pid_t>(monitor.processId()), SIGINT);
    ASSERT_TRUE(monitor.waitForFinished(20000));
    EXPECT_EQ(monitor.exitStatus(), QProcess::CrashExit);  // ended by the signal, as the shell's 130 says
    const CliResult status = robot(crawler.port, {"status", "--json"});
    ASSERT_EQ(status.exitCode, 0) << status.err.toStdString();
    EXPECT_FALSE(status.json()["telemetry"].toBool()) << status.out.toStdString();
    EXPECT_EQ(robot(crawler.port, {"stop"}).exitCode, 0);
}

}  // namespace
}  // namespace crawlerlab::testing

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// `crawlerlab-cli robot` checks what it would send before it opens the port: a parameter that is not a number in
// [0, 1] (NaN passes a plain range check) and a table file with anything the robot cannot hold are refused with
// the element and its cell named, exit code 2, without a robot. A file that passes goes on to open the port
// (here one that does not exist: exit code 1), the end-to-end round trip is in tests/robot/robot_cli_test.cpp.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "cli_runner.h"

namespace crawlerlab::testing {
namespace {

const QString kNoPort = QStringLiteral("/nonexistent/crawler0");

CliResult robot(const QStringList& args) {
    return runCli(QStringList{"robot", "--port", kNoPort} + args, {"LANGUAGE=en"});
}

TEST(CliRobotInput, ParametersThatAreNotNumbersInZeroToOneAreRefused) {
    for (const auto& [name, text] : std::vector<std::pair<QString, QString>>{{"gamma", "nan"},
                                                                             {"alpha", "NaN"},
                                                                             {"epsilon", "inf"},
                                                                             {"gamma", "1.5"},
                                                                             {"alpha", "-0.1"},
                                                                             {"gamma", "x"}}) {
        const auto r = robot({"set", name, text});
        EXPECT_EQ(r.exitCode, 2) << name.toStdString() << " " << text.toStdString();
        EXPECT_EQ(r.err, QString("crawlerlab-cli robot: %1 wants a number in [0, 1], got \"%2\"\n").arg(name, text));
    }
    // A γ of 1, also one that rounds to it in the robot's Q1.15, is refused with the reason (the robot said only
    // "refused: OutOfRange").
    for (const char* one : {"1", "0.99999999999"}) {
        const auto g = robot({"set", "gamma", one});
        EXPECT_EQ(g.exitCode, 2) << one;
        EXPECT_TRUE(g.err.contains("gamma must be below 1 on the robot (at most 0.99997)")) << g.err.toStdString();
    }
    EXPECT_EQ(robot({"set", "gamma", "0.9999"}).exitCode, 1) << "gets as far as the port";
    // So is an algorithm the robot does not have, and a parameter it does not have.
    auto r = robot({"set", "algorithm", "sarsa"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli robot: algorithm is value-iteration (vi, 0) or qlearning (q, 1)\n");
    r = robot({"set", "beta", "0.5"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err,
              "crawlerlab-cli robot: set: unknown parameter \"beta\" (gamma, epsilon, alpha, algorithm, exploration or "
              "seed)\n");
    // A good value gets as far as the port.
    EXPECT_EQ(robot({"set", "alpha", "0.5"}).exitCode, 1);
    EXPECT_EQ(robot({"set", "algorithm", "q"}).exitCode, 1);
}

// A command the robot does not have is a usage error found before the port is opened (which would fail, 1);
// flash may follow the link options as --help shows it, and `put -` reads the table from standard input.
TEST(CliRobotInput, TheCommandIsCheckedBeforeThePortIsOpened) {
    auto r = robot({"bogus"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith("crawlerlab-cli robot: unknown robot command \"bogus\"")) << r.err.toStdString();
    r = robot({"flash"});  // robot --port P flash: flash's own usage (it wants --programmer), not "unknown"
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("robot flash --programmer ID")) << r.err.toStdString();
    QProcess p;
    QProcessEnvironment english = QProcessEnvironment::systemEnvironment();
    english.insert("LANGUAGE", "en");
    p.setProcessEnvironment(english);
    r = runProgramIn(p, "crawlerlab-cli", {"robot", "--port", kNoPort, "put", "-"}, "{\"rows\": 5}");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli robot: put stdin: the file has no rewards or values\n");
}

// A 5 x 5 robot's tables, with one element replaced.
QString tableFile(const QTemporaryDir& dir, const char* table, int index, const QJsonValue& element) {
    QJsonArray rewards, values;
    for (int i = 0; i < 100; ++i) rewards.append(i - 50);
    for (int i = 0; i < 25; ++i) values.append(i / 4.0);
    QJsonArray& list = QByteArray(table) == "rewards" ? rewards : values;
    list[index] = element;
    const QString path = dir.filePath("tables.json");
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(QJsonObject{{"rows", 5}, {"cols", 5}, {"rewards", rewards}, {"values", values}}).toJson());
    return path;
}

TEST(CliRobotInput, ATableWithAnythingTheRobotCannotHoldIsRefusedNamingTheCell) {
    QTemporaryDir dir;
    const struct {
        const char* table;
        int index;
        QJsonValue element;
        const char* message;
    } cases[] = {
        {"rewards", 7, QJsonValue("abc"), "rewards[7] (row 0, column 1, right): expected a number, got \"abc\""},
        {"rewards", 9, QJsonValue(), "rewards[9] (row 0, column 2, down): expected a number, got null"},
        {"values", 3, QJsonObject(), "values[3] (row 0, column 3): expected a number, got an object"},
        {"rewards", 0, 1.5,
         "rewards[0] (row 0, column 0, up): 1.5 is not a whole number of encoder counts from "
         "-32768 to 32767"},
        {"rewards", 99, 32768,
         "rewards[99] (row 4, column 4, right): 32768 is not a whole number of encoder counts "
         "from -32768 to 32767"},
        // Rounded to Q16.16 it is 2^31, which an int32 cannot hold: once stored as -32768.
        {"values", 24, 32767.9999999,
         "values[24] (row 4, column 4): 32767.9999999 is outside what the robot holds, "
         "-32768 to 32767.99998474121"},
        {"values", 12, -32768.00001,
         "values[12] (row 2, column 2): -32768.00001 is outside what the robot holds, "
         "-32768 to 32767.99998474121"},
    };
    for (const auto& c : cases) {
        const QString path = tableFile(dir, c.table, c.index, c.element);
        const auto r = robot({"put", path});
        EXPECT_EQ(r.exitCode, 2) << c.message;
        EXPECT_EQ(r.err.toStdString(),
                  QString("crawlerlab-cli robot: put %1: %2\n").arg(path, c.message).toStdString());
    }
}

// What the robot holds at its limits passes the checks (and the port that does not exist ends it).
TEST(CliRobotInput, TheExtremesTheRobotHoldsPassTheChecks) {
    QTemporaryDir dir;
    for (const auto& [table, element] : std::vector<std::pair<const char*, double>>{
             {"values", -32768}, {"values", 2147483647 / 65536.0}, {"rewards", -32768}, {"rewards", 32767}}) {
        const auto r = robot({"put", tableFile(dir, table, 5, element)});
        EXPECT_EQ(r.exitCode, 1) << table << " " << element << ": " << r.err.toStdString();
        EXPECT_TRUE(r.err.contains("cannot open")) << r.err.toStdString();
    }
}

TEST(CliRobotInput, ATableFileWithAKeyTwiceOrNotJsonIsRefused) {
    QTemporaryDir dir;
    const QString path = dir.filePath("t.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"values": [1], "values": [2]})");
    f.close();
    auto r = robot({"put", path});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, QString("crawlerlab-cli robot: put %1: values: the key appears twice\n").arg(path));
    r = robot({"put", "/dev/zero"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli robot: put /dev/zero: it is a device or a pipe, not a regular file\n");
}

// What `robot get --out` writes and nothing else: a misspelt key, a checksum that is not the table's (a table
// edited after get) and a syntax error are refused, the last with its line and column. All were "put: ok" or
// Qt's words without a place.
TEST(CliRobotInput, AnUnknownKeyAWrongChecksumOrASyntaxErrorIsRefusedSayingWhere) {
    QTemporaryDir dir;
    const QString path = dir.filePath("t.json");
    const auto put = [&](const QByteArray& text) {
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(text);
        f.close();
        return robot({"put", path});
    };
    auto r = put(R"({"rows": 1, "cols": 1, "values": [0], "speed": 3})");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.toStdString(), QString("crawlerlab-cli robot: put %1: speed: unknown key (expected rows, cols, "
                                           "rewards, values, rewards_crc, values_crc)\n")
                                       .arg(path)
                                       .toStdString());
    r = put(R"({"rows": 1, "cols": 1, "values": [0], "values_crc": 1})");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith(QString("crawlerlab-cli robot: put %1: values_crc: 1 is not the checksum of the "
                                         "values (")
                                     .arg(path)))
        << r.err.toStdString();
    // One value short, with its checksum left in: the count is what is wrong, not the checksum.
    r = put(R"({"rows": 1, "cols": 2, "values": [0], "values_crc": 1})");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.toStdString(),
              QString("crawlerlab-cli robot: put %1: values: 1 elements, the file's 1x2 grid has 2\n")
                  .arg(path)
                  .toStdString());
    r = put("{\n  \"values\": [1,\n    2 3]\n}\n");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith(QString("crawlerlab-cli robot: put %1: line 3, column ").arg(path)))
        << r.err.toStdString();
}

}  // namespace
}  // namespace crawlerlab::testing

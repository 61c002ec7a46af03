// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab-cli given what an adversarial user gives it: runs counted in episodes that can never end, devices
// and FIFOs as files, a policy that takes actions a cell does not have, an experiment whose runs fail, names
// with terminal escape sequences, numbers just outside a range. Each ends with one clear line and exit code 2
// (or works), never with a hang or a crash.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "cli_runner.h"

namespace crawlerlab::testing {
namespace {

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

const QStringList kEnglish = {"LANGUAGE=en"};

TEST(CliRobustness, CountingEpisodesWhereNoneCanEndIsRefused) {
    const auto r = runCli({"learn", "preset:flat", "--algorithm", "qlearning", "--episodes", "5"}, kEnglish);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err,
              "crawlerlab-cli learn: --episodes: preset:flat has no terminal cell and no dead end, so an "
              "episode never ends; use --steps N\n");
}

// The dead end at the right is behind a wall: every episode ends at the step limit of 10000, also in a world
// without a terminal.
TEST(CliRobustness, EpisodesWhoseEndIsOutOfReachStopAtTheEpisodeStepLimit) {
    QTemporaryDir dir;
    const QString world = dir.filePath("walled.world.json");
    writeText(world, R"({"format": "crawlerlab.world", "version": 1, "rows": 1, "cols": 4, "map": ["S.#."]})");
    const auto r = runCli({"learn", world, "--algorithm", "qlearning", "--episodes", "2", "--json"}, kEnglish);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json()["episodes"].toInt(), 2);
    EXPECT_EQ(r.json()["steps"].toInt(), 20000);
}

TEST(CliRobustness, AnExperimentCountingEpisodesWhereNoneCanEndIsRefused) {
    QTemporaryDir dir;
    const QString file = dir.filePath("endless.experiment.json");
    writeText(file, R"({"episodes": 3, "seeds": 1,
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "qlearning", "parameters": {}}})");
    const auto r = runCli({"experiment", file, "--out", dir.filePath("out"), "--quiet"}, kEnglish);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.endsWith(file + ": episodes: the environment gridworld has no terminal cell and no dead end, "
                                      "so an episode never ends; give \"steps\"\n"))
        << r.err.toStdString();
}

// A value's label is the experiment file's own text: as a file name it stays inside the output folder ("../../x"
// wrote two folders up, "/abs" at the root), and a label that had to change gets its value's number.
TEST(CliRobustness, AnExperimentsLabelsNeverWriteOutsideItsFolder) {
    QTemporaryDir dir;
    const QString file = dir.filePath("labels.experiment.json");
    writeText(file, R"({"steps": 20, "seeds": 1,
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "qlearning", "parameters": {}},
        "sweep": {"parameter": "environment", "values": [
            {"label": "../../escaped", "plugin": "gridworld", "parameters": {"world": "preset:flat"}},
            {"label": "/abs", "plugin": "gridworld", "parameters": {"world": "preset:flat"}},
            {"label": "plain", "plugin": "gridworld", "parameters": {"world": "preset:flat"}}]}})");
    const QString out = dir.filePath("a/b/out");
    const auto r = runCli({"experiment", file, "--out", out, "--quiet"}, kEnglish);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath("a/escaped-seed1.json")));
    EXPECT_FALSE(QFile::exists(dir.filePath("a/b/escaped-seed1.json")));
    const QStringList written = QDir(out + "/policies").entryList({"*.json"}, QDir::Files, QDir::Name);
    EXPECT_EQ(written, QStringList({"_.._escaped-value1-seed1.json", "_abs-value2-seed1.json", "plain-seed1.json"}));
}

// /dev/zero never ends and a FIFO without a writer never opens: both are refused before anything is read.
TEST(CliRobustness, SolveRefusesADeviceAndAFifoAtOnce) {
    QTemporaryDir dir;
    const QString fifo = dir.filePath("world.fifo");
    ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QElapsedTimer t;
    t.start();
    for (const QString& path : {QStringLiteral("/dev/zero"), fifo}) {
        const auto r = runCli({"solve", path}, kEnglish);
        EXPECT_EQ(r.exitCode, 2) << path.toStdString();
        EXPECT_EQ(r.err,
                  "crawlerlab-cli solve: " + path + ": cannot read: it is a device or a pipe, not a regular file\n");
    }
    EXPECT_LT(t.elapsed(), 30000);
}

// "-" is standard input: a world piped in is solved like the file; an empty name is refused in one line.
TEST(CliRobustness, AWorldComesFromStandardInputAsFromItsFile) {
    const QString file = QStringLiteral(CRAWLERLAB_SOURCE_DIR "/worlds/sutton-3.5.world.json");
    const auto fromFile = runCli({"solve", file, "--json"}, kEnglish);
    ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err.toStdString();
    QProcess p;
    p.setStandardInputFile(file);
    const auto piped = runCliIn(p, {"solve", "-", "--json"});
    ASSERT_EQ(piped.exitCode, 0) << piped.err.toStdString();
    EXPECT_EQ(piped.json()["policy"], fromFile.json()["policy"]);
    EXPECT_EQ(piped.json()["policy"].toArray().size(), 5);
    const auto empty = runCli({"solve", ""}, kEnglish);
    EXPECT_EQ(empty.exitCode, 2);
    EXPECT_EQ(empty.err, "crawlerlab-cli solve: : cannot read: no file is named (the path is empty)\n");
}

TEST(CliRobustness, APolicyTakingAnActionACellDoesNotHaveNamesTheCell) {
    QTemporaryDir dir;
    const auto solved = runCli({"solve", "preset:flat", "--gamma", "0.95", "--json"});
    ASSERT_EQ(solved.exitCode, 0);
    const QString file = dir.filePath("policy.json");
    const auto withCell = [&](const QJsonValue& action) {
        QJsonObject o = solved.json();
        QJsonArray rows = o["policy"].toArray();
        QJsonArray top = rows[0].toArray();
        top[0] = action;
        rows[0] = top;
        o["policy"] = rows;
        writeText(file, QJsonDocument(o).toJson());
        return runCli({"evaluate", "preset:flat", "--policy", file}, kEnglish);
    };
    // Row 0, column 0 of flat: only down and right lead anywhere (edges block).
    auto r = withCell(QStringLiteral("up"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli evaluate: " + file +
                         ": policy[0][0]: up is not available in cell (0,0) (available: down, right)\n");
    r = withCell(QJsonValue());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli evaluate: " + file +
                         ": policy[0][0]: null, but cell (0,0) has actions (down, right): name one\n");
    EXPECT_EQ(withCell(QStringLiteral("right")).exitCode, 0);
}

// One value of the sweep breaks at step 6, the other never: the good runs are written, the command fails (a
// run-time failure, exit code 1).
TEST(CliRobustness, AnExperimentWithStoppedRunsWritesTheOthersAndFails) {
    QTemporaryDir dir;
    const QString file = dir.filePath("half.experiment.json");
    writeText(file, R"({"name": "half", "steps": 100, "seeds": [1, 2],
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "throw"}},
        "sweep": {"parameter": "after", "values": [5, 1000000000]}})");
    const QStringList environment = {"LANGUAGE=en",
                                     QStringLiteral("CRAWLERLAB_PLUGIN_PATH=" CRAWLERLAB_TEST_PLUGIN_DIR)};
    const auto r =
        runCli({"experiment", file, "--out", dir.filePath("out"), "--quiet", "--size", "200x150"}, environment);
    EXPECT_EQ(r.exitCode, 1);
    for (int seed : {1, 2})
        EXPECT_TRUE(r.err.contains(QString("5, seed %1: the run stopped: after step 5: the agent test-faulty threw an "
                                           "exception in act(): student bug in act()\n")
                                       .arg(seed)))
            << r.err.toStdString();
    EXPECT_TRUE(
        r.err.endsWith("crawlerlab-cli experiment: 2 of 4 runs stopped (see above) and are left out of the "
                       "summary\n"))
        << r.err.toStdString();
    EXPECT_TRUE(QFile::exists(dir.filePath("out/summary.json")));
    EXPECT_TRUE(r.out.contains(QRegularExpression("\n5 +[0-9.]+  every run stopped\n"))) << r.out.toStdString();
    QFile summary(dir.filePath("out/summary.csv"));
    ASSERT_TRUE(summary.open(QIODevice::ReadOnly));
    const QStringList rows = QString::fromUtf8(summary.readAll()).split('\n', Qt::SkipEmptyParts);
    EXPECT_TRUE(rows.contains("5,0,,,,,,,,"))
        << "no figures for a value whose every run stopped, not zeros: " << rows.join(" | ").toStdString();
    // When every run stops there is nothing to summarise: nothing is written.
    writeText(file, R"({"name": "none", "steps": 100, "seeds": [1, 2],
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "test-faulty", "parameters": {"fault": "throw", "after": 5}}})");
    const auto none = runCli({"experiment", file, "--out", dir.filePath("none"), "--quiet"}, environment);
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_TRUE(none.err.endsWith("crawlerlab-cli experiment: " + file +
                                  ": all 2 runs stopped (see above); nothing was written\n"))
        << none.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath("none/summary.json")));
}

TEST(CliRobustness, ControlCharactersInAWorldsNameReachTheTerminalEscaped) {
    QTemporaryDir dir;
    const QString world = dir.filePath("evil.world.json");
    writeText(world,
              "{\"format\": \"crawlerlab.world\", \"version\": 1, \"rows\": 1, \"cols\": 2, \"map\": [\"ST\"],"
              " \"name\": \"Red\\u001b[31m\\nsplit\\u202e\"}");
    const auto r = runCli({"solve", world}, kEnglish);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_FALSE(r.out.contains(QChar(0x1b)));
    EXPECT_FALSE(r.out.contains(QChar(0x202e)));
    EXPECT_TRUE(r.out.startsWith("Red\\x1b[31m\\x0asplit\\u202e: converged after ")) << r.out.toStdString();
    // tabulate's summary line too (it printed the name raw).
    const auto tabulated = runCli({"tabulate", world, "--out", dir.filePath("evil.tsv")}, kEnglish);
    ASSERT_EQ(tabulated.exitCode, 0) << tabulated.err.toStdString();
    EXPECT_TRUE(tabulated.out.startsWith("Red\\x1b[31m\\x0asplit\\u202e: 1 x 2 states")) << tabulated.out.toStdString();
}

TEST(CliRobustness, ANumberJustOutsideItsRangeIsPrintedWithEnoughDigits) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "1.0000001"}, kEnglish);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "crawlerlab-cli solve: --gamma: 1.0000001 is out of range [0, 1]\n");
}

// γ = 0 is a world's best immediate reward; solve and learn take it alike.
TEST(CliRobustness, SolveAndLearnBothTakeGammaZero) {
    const auto solved = runCli({"solve", "preset:flat", "--gamma", "0", "--json"}, kEnglish);
    ASSERT_EQ(solved.exitCode, 0) << solved.err.toStdString();
    EXPECT_EQ(solved.json()["stop"].toString(), "converged");
    EXPECT_EQ(solved.json()["values"].toArray()[2].toArray()[1].toDouble(), 1);  // left on the ground pays +1
    const auto learned = runCli({"learn", "preset:flat", "--gamma", "0", "--steps", "10", "--quiet"}, kEnglish);
    EXPECT_EQ(learned.exitCode, 0) << learned.err.toStdString();
}

}  // namespace
}  // namespace crawlerlab::testing

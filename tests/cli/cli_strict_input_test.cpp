// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What a command line may not slip past the programs (docs/cli.md): an empty file, folder, port or name, a
// number with spaces around it or in hex, and words after a robot command are usage errors (exit 2), found
// before any work is done, so nothing is written and no robot is asked.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include "cli_runner.h"

using namespace crawlerlab::testing;

namespace {

struct Case {
    const char* program;
    QStringList args;
    const char* says;  // what stderr holds
};

// Runs each case in a fresh empty folder, which must stay empty: the usage error comes before any work.
void expectUsageErrors(const std::vector<Case>& cases) {
    for (const Case& c : cases) {
        QTemporaryDir dir;
        ASSERT_TRUE(dir.isValid());
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("LANGUAGE", "en");
        p.setProcessEnvironment(env);
        p.setWorkingDirectory(dir.path());
        const CliResult r = runProgramIn(p, c.program, c.args);
        const std::string shown = (c.args.join(' ') + " -> " + r.err).toStdString();
        EXPECT_EQ(r.exitCode, 2) << shown;
        EXPECT_TRUE(r.err.contains(c.says)) << shown;
        EXPECT_TRUE(QDir(dir.path()).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden)) << shown;
    }
}

// No robot answers here: a usage error must come before the port is opened (which would be exit 1).
const QString kNoPort = QStringLiteral("/nonexistent/crawlerlab-no-robot");

}  // namespace

TEST(CliStrictInput, EmptyNamesAreUsageErrorsBeforeAnyWork) {
    const char* cli = "crawlerlab-cli";
    expectUsageErrors({
        // Once looped for ever, its memory growing without bound.
        {cli, {"render", "crawler:carpet", "--frames", "", "--steps", "2"}, "--frames: the value is empty"},
        // Once wrote the experiment's files into the current folder.
        {cli, {"experiment", "small.experiment.json", "--out", ""}, "--out: the value is empty"},
        {cli, {"robot", "--port", "", "hello"}, "--port: the value is empty"},
        {cli, {"robot", "--port", kNoPort, "get", "--out", ""}, "--out: the value is empty"},
        {cli, {"learn", "preset:flat", "--csv", ""}, "--csv: the value is empty"},
        {cli, {"robot", "flash", "--image", ""}, "--image: the value is empty"},
        {cli, {"robot", "flash", "--programmer", "", "--port", kNoPort}, "--programmer: the value is empty"},
        {cli, {"grade", "a.json", "--junit", ""}, "--junit: the value is empty"},
        {cli, {"grade", "a.json", "--summary=", "--junit", "j.xml"}, "--summary: the value is empty"},
        {cli, {"solve", "preset:flat", "--language", ""}, "--language needs a language"},
        {cli, {"solve", "preset:flat", "--language="}, "--language needs a language"},
        {cli, {"solve", "preset:flat", "--language", "de", "--language"}, "--language needs a language"},
        {"crawlerlab-vcrawler", {"--pty", "", "--seconds", "0.01"}, "--pty: the value is empty"},
        {"crawlerlab-vcrawler", {"--programmer-pty", "", "--seconds", "0.01"}, "--programmer-pty: the value is empty"},
        {"crawlerlab-vcrawler", {"--elf", "", "--seconds", "0.01"}, "--elf: the value is empty"},
    });
}

TEST(CliStrictInput, NumbersWithSpacesOrInHexAreRefusedEverywhere) {
    const char* cli = "crawlerlab-cli";
    const char* vcrawler = "crawlerlab-vcrawler";
    expectUsageErrors({
        {cli, {"learn", "preset:flat", "--gamma", " 0.5"}, "is not a number"},
        {cli, {"learn", "preset:flat", "--epsilon", "\t0.5\n"}, "is not a number"},
        {cli, {"learn", "preset:flat", "--algorithm", "qlearning", "--alpha", "0.5 "}, "is not a number"},
        {cli, {"learn", "preset:flat", "--set", "gamma= 0.5"}, "is not a number"},
        {cli, {"learn", "preset:flat", "--set", "gamma=0.5,gamma=0.6"}, "--set: gamma is given twice"},
        {cli, {"learn", "preset:flat", "--gamma", "0.5", "--set", "gamma=0.6"}, "--set: gamma is given by --gamma too"},
        {cli, {"robot", "--port", kNoPort, "set", "gamma", " 0.5"}, "gamma wants a number in [0, 1]"},
        {cli, {"robot", "--port", kNoPort, "set", "seed", " 7"}, "seed wants a whole number"},
        {cli, {"robot", "--port", kNoPort, "set", "seed", "0x10"}, "seed wants a whole number"},
        {cli, {"render", "crawler:carpet", "--sheet", "s.png", "--size", " 64x64"}, "--size: expected WxH"},
        {cli, {"render", "crawler:carpet", "--sheet", "s.png", "--steps", "0x10"}, "--steps: expected a whole"},
        {vcrawler, {"--seconds", " 1"}, "--seconds  1: wants seconds"},
        {vcrawler, {"--seconds", "0x10"}, "--seconds 0x10: wants seconds"},
        {vcrawler, {"--speed", " 2"}, "--speed  2: wants realtime"},
        {vcrawler, {"--drop", " 0.1"}, "--drop  0.1: wants a probability"},
        {vcrawler, {"--slip", "0.1\n"}, "--slip 0.1\n: wants a number"},
        {vcrawler, {"--grid", " 5x5"}, "--grid  5x5: wants RxC"},
        {vcrawler, {"--grid", "5x 5"}, "--grid 5x 5: wants RxC"},
    });
}

TEST(CliStrictInput, WordsAfterARobotCommandAreUsageErrors) {
    const char* cli = "crawlerlab-cli";
    expectUsageErrors({
        {cli, {"robot", "--port", kNoPort, "stop", "start"}, "stop: unexpected argument \"start\""},
        {cli, {"robot", "--port", kNoPort, "hello", "extra"}, "hello: unexpected argument \"extra\""},
        {cli, {"robot", "--port", kNoPort, "get", "--out", "f.json", "extra"}, "get: unexpected argument"},
        {cli, {"robot", "--port", kNoPort, "set", "gamma", "0.5", "0.6"}, "set: unexpected argument \"0.6\""},
    });
}

#ifdef CRAWLERLAB_PYTHON_AGENTS
// `-` as a written file is standard output, as everywhere (not a file named "-"), and an output that cannot be
// written is a run-time failure (exit 1), not a usage error.
TEST(CliStrictInput, GradeWritesDashToStandardOutputAndFailsAtRunTimeOnAnUnwritableFile) {
    const QString assignment = QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/data/isolation.assignment.json");
    const QString agent = QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/agents/well_behaved.py");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    for (const char* option : {"--junit", "--summary"}) {
        QProcess p;
        p.setWorkingDirectory(dir.path());
        // --summary grades a folder of submissions: one student's, a link to the grader tests' well-behaved agent.
        QDir(dir.path()).mkpath("handed-in");
        QFile::link(agent, dir.filePath("handed-in/student.py"));
        const QStringList where = QString(option) == "--summary"
                                      ? QStringList{"--submissions", dir.filePath("handed-in")}
                                      : QStringList{"--algorithm", agent};
        const CliResult r =
            runProgramIn(p, "crawlerlab-cli", QStringList{"grade", assignment} + where + QStringList{option, "-"});
        EXPECT_EQ(r.exitCode, 0) << option << r.err.toStdString();
        EXPECT_TRUE(r.out.startsWith(QString(option) == "--junit" ? "<?xml" : "submission")) << r.out.toStdString();
        EXPECT_TRUE(r.err.contains("PASS  2/2  repeats itself")) << r.err.toStdString();
        EXPECT_FALSE(QFileInfo::exists(dir.filePath("-"))) << option;
    }
    expectUsageErrors({{"crawlerlab-cli",
                        {"grade", assignment, "--submissions", "/nonexistent", "--junit", "-", "--summary", "-"},
                        "only one of them can be standard output"}});
    QFile blocker(dir.filePath("a-file"));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    const CliResult r = runCli({"grade", assignment, "--algorithm", agent, "--junit", dir.filePath("a-file/j.xml")});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("--junit " + dir.filePath("a-file/j.xml") + ": ")) << r.err.toStdString();
}
#endif

// A second crawler on a running one's --pty path would take its link over and delete it at exit, leaving the
// first robot without a port: it is refused. A link to a pseudo-terminal that nobody holds any more is replaced.
TEST(CliStrictInput, ASecondCrawlerDoesNotTakeOverARunningOnesLink) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString link = dir.filePath("robot");
    QProcess first;
    first.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-vcrawler"), {"--pty", link});
    ASSERT_TRUE(first.waitForStarted());
    for (int i = 0; i < 500 && QFileInfo(link).symLinkTarget().isEmpty(); ++i) QThread::msleep(10);
    const QString target = QFileInfo(link).symLinkTarget();
    ASSERT_FALSE(target.isEmpty());
    QProcess p;
    const CliResult second = runProgramIn(p, "crawlerlab-vcrawler", {"--pty", link, "--seconds", "0.01"});
    EXPECT_EQ(second.exitCode, 1) << second.err.toStdString();
    EXPECT_TRUE(second.err.contains(link + ": a running program's pseudo-terminal (" + target + ") is there"))
        << second.err.toStdString();
    EXPECT_EQ(QFileInfo(link).symLinkTarget(), target);  // still the first robot's port
    first.terminate();
    ASSERT_TRUE(first.waitForFinished(10000));
    // A link left behind (its pseudo-terminal closed) is replaced.
    QFile::remove(link);
    ASSERT_TRUE(QFile::link(QStringLiteral("/dev/pts/999999"), link));
    QProcess q;
    const CliResult third = runProgramIn(q, "crawlerlab-vcrawler", {"--pty", link, "--seconds", "0.01"});
    EXPECT_EQ(third.exitCode, 0) << third.err.toStdString();
}

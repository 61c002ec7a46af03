// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The command-line conventions of every program (docs/cli.md): --version, the exit codes 0/1/2/3, `-` for
// standard input and output, JSON numbers as the shortest text that reads back to the stored float, and
// crawlerlab-vcrawler's checked options; the manual pages hold what --help says.
#include <gtest/gtest.h>

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <charconv>
#include <string>

#include "cli_runner.h"

using namespace crawlerlab::testing;

namespace {

// The programs in English and without a display, as in the other CLI tests.
CliResult runProgram(const QString& program, const QStringList& args, const QByteArray& input = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("LANGUAGE", "en");
    p.setProcessEnvironment(env);
    return runProgramIn(p, program, args, input);
}

QByteArray contentOf(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

TEST(CliConventions, EveryProgramPrintsItsVersion) {
    for (const QString& program : {QStringLiteral("crawlerlab-cli"), QStringLiteral("crawlerlab-vcrawler")}) {
        const auto r = runProgram(program, {"--version"});
        EXPECT_EQ(r.exitCode, 0) << program.toStdString();
        EXPECT_EQ(r.out, program + " " CRAWLERLAB_VERSION "\n");
    }
    const auto gui = runProgram("crawlerlab", {"--version"});
    EXPECT_EQ(gui.exitCode, 0);
    EXPECT_EQ(gui.out, "CrawlerLab " CRAWLERLAB_VERSION "\n");
    // After a command and its options too, as --help: no usage error, nothing run.
    const auto late = runCli({"solve", "preset:flat", "--json", "--version"});
    EXPECT_EQ(late.exitCode, 0) << late.err.toStdString();
    EXPECT_EQ(late.out, "crawlerlab-cli " CRAWLERLAB_VERSION "\n");
}

// A result that does not reach standard output (a full disk) is a run-time failure, not a silent success.
TEST(CliConventions, AStandardOutputThatCannotBeWrittenIsARunTimeFailure) {
    for (const QStringList& args : {QStringList{"solve", "preset:sutton-3.5", "--json"},
                                    QStringList{"learn", "preset:flat", "--steps", "100", "--csv", "-"}}) {
        QProcess p;
        p.setStandardOutputFile(QStringLiteral("/dev/full"));
        const CliResult r = runCliIn(p, args);
        EXPECT_EQ(r.exitCode, 1) << args.join(' ').toStdString();
        EXPECT_TRUE(r.err.endsWith("crawlerlab-cli: cannot write standard output: No space left on device\n"))
            << r.err.toStdString();
    }
}

TEST(CliConventions, TheFourExitCodesAreDistinct) {
    EXPECT_EQ(runCli({"solve", "preset:flat", "--gamma", "0.9"}).exitCode, 0);
    // A run-time failure: the output cannot be written (a folder that does not exist).
    const auto unwritable = runCli({"learn", "preset:flat", "--steps", "5", "--csv", "/nonexistent/dir/run.csv"});
    EXPECT_EQ(unwritable.exitCode, 1);
    EXPECT_TRUE(unwritable.err.startsWith("crawlerlab-cli learn: --csv /nonexistent/dir/run.csv"))
        << unwritable.err.toStdString();
    EXPECT_EQ(runCli({"solve", "preset:flat", "--frobnicate"}).exitCode, 2);
    EXPECT_EQ(runCli({"solve", "preset:flat", "--gamma", "1"}).exitCode, 3);
}

TEST(CliConventions, DashReadsTheWorldFromStandardInput) {
    const QByteArray world = contentOf(CRAWLERLAB_SOURCE_DIR "/worlds/sutton-3.5.world.json");
    ASSERT_FALSE(world.isEmpty());
    const auto piped = runProgram("crawlerlab-cli", {"solve", "-", "--gamma", "0.9", "--json"}, world);
    ASSERT_EQ(piped.exitCode, 0) << piped.err.toStdString();
    EXPECT_EQ(piped.out, runCli({"solve", "preset:sutton-3.5", "--gamma", "0.9", "--json"}).out);
    const auto broken = runProgram("crawlerlab-cli", {"solve", "-"}, "{\"rows\": 2");
    EXPECT_EQ(broken.exitCode, 2);
    EXPECT_TRUE(broken.err.contains("stdin: line ")) << broken.err.toStdString();
    EXPECT_EQ(runProgram("crawlerlab-cli", {"solve", "-"}, "").exitCode, 2);
}

TEST(CliConventions, DashWritesTheOutputToStandardOutputAndTheSummaryToStandardError) {
    QTemporaryDir dir;
    const QString file = dir.filePath("snow.world.json");
    ASSERT_EQ(runCli({"tabulate", "crawler:snow", "--out", file}).exitCode, 0);
    const auto tabulated = runCli({"tabulate", "crawler:snow", "--out", "-"});
    ASSERT_EQ(tabulated.exitCode, 0) << tabulated.err.toStdString();
    EXPECT_EQ(tabulated.out.toUtf8(), contentOf(file));
    EXPECT_TRUE(tabulated.err.contains("424 (state, action) pairs")) << tabulated.err.toStdString();

    const QString csv = dir.filePath("run.csv");
    ASSERT_EQ(runCli({"learn", "preset:flat", "--steps", "50", "--seed", "3", "--csv", csv}).exitCode, 0);
    const auto learned = runCli({"learn", "preset:flat", "--steps", "50", "--seed", "3", "--csv", "-"});
    ASSERT_EQ(learned.exitCode, 0) << learned.err.toStdString();
    EXPECT_EQ(learned.out.toUtf8(), contentOf(csv));
    EXPECT_TRUE(learned.err.contains("after 50 steps")) << learned.err.toStdString();
}

TEST(CliConventions, JsonNumbersAreTheShortestTextOfTheStoredFloat) {
    const auto r = runCli({"solve", "preset:flat", "--gamma", "0.95", "--json"});
    ASSERT_EQ(r.exitCode, 0);
    // The paper's 10-step gait pays 4 in 10 steps; the float 0.4 is 0.4000000059604645 as a double.
    EXPECT_TRUE(r.out.contains("\"average_reward\":0.4,")) << r.out.toStdString();
    // Every number has at most 9 significant digits (enough for any float) and is the shortest text of its float.
    const QRegularExpression number(QStringLiteral("-?[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?"));
    int checked = 0;
    for (const QRegularExpressionMatch& m : number.globalMatch(r.out)) {
        const std::string text = m.captured().toStdString();
        float parsed = 0;
        std::from_chars(text.data(), text.data() + text.size(), parsed);
        char shortest[32];
        const auto end = std::to_chars(shortest, shortest + sizeof shortest, parsed);
        const double asDouble = std::stod(text), fromShortest = std::stod(std::string(shortest, end.ptr));
        EXPECT_EQ(asDouble, fromShortest) << text << " is not the shortest text of its float " << shortest;
        ++checked;
    }
    EXPECT_GT(checked, 50);
}

TEST(VcrawlerOptions, BadNumbersAreUsageErrorsNamingTheOption) {
    const struct {
        QStringList args;
        const char* says;
    } bad[] = {
        {{"--drop", "2"}, "--drop 2: wants a probability from 0 to 1"},
        {{"--corrupt", "nan"}, "--corrupt nan: wants a probability"},
        {{"--seed", "-1"}, "--seed -1: wants a whole number"},
        {{"--seed", "1.5"}, "--seed 1.5: wants a whole number"},
        {{"--seconds", "3x"}, "--seconds 3x: wants seconds"},
        {{"--grid", "11x5"}, "--grid 11x5: wants RxC, each from 2 to 10"},
        {{"--grid", "5x5x"}, "--grid 5x5x: wants RxC"},
        {{"--speed", "0"}, "--speed 0: wants realtime, max or a factor"},
        {{"--speed", ""}, "--speed : wants realtime, max or a factor"},
        {{"--elf"}, "unknown or incomplete argument --elf"},
        {{"--frobnicate", "1"}, "unknown argument --frobnicate"},
    };
    for (const auto& c : bad) {
        const auto r = runProgram("crawlerlab-vcrawler", c.args);
        EXPECT_EQ(r.exitCode, 2) << c.says;
        EXPECT_TRUE(r.err.startsWith(QString("crawlerlab-vcrawler: ") + c.says)) << r.err.toStdString();
        EXPECT_TRUE(r.err.contains("usage: crawlerlab-vcrawler")) << c.says;
    }
    const auto missing = runProgram("crawlerlab-vcrawler", {"--elf", "/nonexistent.elf", "--seconds", "0.01"});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("cannot read the firmware /nonexistent.elf")) << missing.err.toStdString();
}

#ifdef CRAWLERLAB_MAN_PAGES
// help2man made the pages from --help at build time (packaging/CMakeLists.txt): each option and each command
// that --help names is in its page.
TEST(ManPages, HoldEveryOptionAndCommandThatHelpNames) {
    for (const QString& program :
         {QStringLiteral("crawlerlab-cli"), QStringLiteral("crawlerlab-vcrawler"), QStringLiteral("crawlerlab")}) {
        const QString page = QString::fromUtf8(contentOf(CRAWLERLAB_BINARY_DIR "/packaging/man/" + program + ".1"));
        ASSERT_FALSE(page.isEmpty()) << program.toStdString();
        const QString help = runProgram(program, {"--help"}).out;
        const QRegularExpression word(program == "crawlerlab-cli" ? "crawlerlab-cli ([a-z]+) " : "(--[a-z-]+)");
        int found = 0;
        for (const QRegularExpressionMatch& m : word.globalMatch(help)) {
            QString inPage = m.captured(1);
            inPage.replace("-", "\\-");  // roff writes a hyphen-minus as \-
            EXPECT_TRUE(page.contains(inPage) || page.contains(m.captured(1)))
                << program.toStdString() << ": " << m.captured(1).toStdString();
            ++found;
        }
        EXPECT_GT(found, 5) << program.toStdString();
    }
}
#endif

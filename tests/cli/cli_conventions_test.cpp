// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The command-line conventions of every program (docs/cli.md): --version, the exit codes 0/1/2/3, `-` for
// standard input and output, JSON numbers as the shortest text that reads back to the stored float, and
// crawlerlab-vcrawler's checked options; the manual pages hold what --help says.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <charconv>
#include <string>
#include <utility>
#include <vector>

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
    for (const QString& program : {QStringLiteral("crawlerlab-cli"), QStringLiteral("crawlerlab-vcrawler")}) {
        QProcess p;
        p.setStandardOutputFile(QStringLiteral("/dev/full"));
        const CliResult r = runProgramIn(p, program, {"--version"});
        EXPECT_EQ(r.exitCode, 1) << program.toStdString();
        EXPECT_EQ(r.err, program + ": cannot write standard output: No space left on device\n");
    }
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

// The workbench's command line keeps the same conventions, before it needs a display: a wrong option or a missing
// value is a usage error, a --version or --help that cannot be written a failure, and its help names the program.
TEST(CliConventions, TheWorkbenchsCommandLineKeepsTheConventions) {
    for (const QStringList& args : {QStringList{"--bogus"}, QStringList{"--language"}, QStringList{"--screenshot"}}) {
        const CliResult r = runProgram("crawlerlab", args);
        EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString() << r.err.toStdString();
        EXPECT_TRUE(r.err.startsWith("crawlerlab: ")) << r.err.toStdString();
    }
    for (const char* option : {"--version", "--help"}) {
        QProcess p;
        p.setStandardOutputFile(QStringLiteral("/dev/full"));
        EXPECT_EQ(runProgramIn(p, "crawlerlab", {option}).exitCode, 1) << option;
    }
    const CliResult help = runProgram("crawlerlab", {"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.startsWith("Usage: crawlerlab [options] [FILE]")) << help.out.toStdString();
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

// `-` everywhere a file is read: evaluate's policy, an experiment; an output that is a folder refuses it.
TEST(CliConventions, DashIsStandardInputOrOutputWhereverAFileIsReadOrWritten) {
    const auto solved = runCli({"solve", "preset:sutton-3.5", "--json"});
    ASSERT_EQ(solved.exitCode, 0);
    QTemporaryDir dir;
    const QString policy = dir.filePath("p.json");
    QFile file(policy);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(solved.out.toUtf8());
    file.close();
    const auto fromFile = runCli({"evaluate", "preset:sutton-3.5", "--policy", policy, "--json"});
    const auto piped =
        runProgram("crawlerlab-cli", {"evaluate", "preset:sutton-3.5", "--policy", "-", "--json"}, solved.out.toUtf8());
    ASSERT_EQ(piped.exitCode, 0) << piped.err.toStdString();
    EXPECT_EQ(piped.out, fromFile.out);
    const auto both = runProgram("crawlerlab-cli", {"evaluate", "-", "--policy", "-"}, solved.out.toUtf8());
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_TRUE(both.err.contains("cannot both be -")) << both.err.toStdString();

    // An experiment on standard input, its results into a folder.
    const QByteArray experiment = R"({"name": "piped", "steps": 20, "seeds": 1,
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "valueiteration", "parameters": {}}})";
    const auto ran =
        runProgram("crawlerlab-cli", {"experiment", "-", "--out", dir.filePath("e"), "--quiet"}, experiment);
    ASSERT_EQ(ran.exitCode, 0) << ran.err.toStdString();
    EXPECT_TRUE(ran.out.startsWith("piped: 1 runs")) << ran.out.toStdString();
    // The optimal gait's average is a float: the shortest text of that float, not of its widening to a double.
    const QString summary = QString::fromUtf8(contentOf(dir.filePath("e/summary.json")));
    const QRegularExpressionMatch optimal =
        QRegularExpression(QStringLiteral("\"optimal_average\": ([-0-9.e+]+)")).match(summary);
    ASSERT_TRUE(optimal.hasMatch()) << summary.toStdString();
    char shortest[32];
    const auto end = std::to_chars(shortest, shortest + sizeof shortest, optimal.captured(1).toFloat());
    EXPECT_EQ(optimal.captured(1).toStdString(), std::string(shortest, end.ptr)) << summary.toStdString();
    const auto badExperiment = runProgram("crawlerlab-cli", {"experiment", "-", "--out", dir.filePath("f")}, "[");
    EXPECT_EQ(badExperiment.exitCode, 2);
    EXPECT_TRUE(badExperiment.err.contains("crawlerlab-cli experiment: stdin: not JSON"))
        << badExperiment.err.toStdString();

    // Folders of files cannot be one stream: a usage error that says so, and nothing is made.
    const auto frames = runCli({"render", "crawler:carpet", "--frames", "-"});
    EXPECT_EQ(frames.exitCode, 2);
    EXPECT_TRUE(frames.err.contains("--frames -: the frames are a folder")) << frames.err.toStdString();
    const auto results = runCli({"experiment", "-", "--out", "-"});
    EXPECT_EQ(results.exitCode, 2);
    EXPECT_TRUE(results.err.contains("--out -: the results are a folder")) << results.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists("-"));
}

// A standard input that is closed or a folder says so, rather than "the file is empty".
TEST(CliConventions, AClosedStandardInputIsNamedAsSuch) {
    QProcess closed;
    closed.setChildProcessModifier([] { ::close(0); });
    const auto r = runProgramIn(closed, "crawlerlab-cli", {"solve", "-"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.endsWith("stdin: cannot read: standard input is closed\n")) << r.err.toStdString();
    QProcess folder;
    folder.setStandardInputFile(QDir::tempPath());
    const auto f = runProgramIn(folder, "crawlerlab-cli", {"solve", "-"});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_TRUE(f.err.endsWith("stdin: cannot read: standard input is a directory, not a file\n"))
        << f.err.toStdString();
}

// Exit codes as docs/cli.md has them: an output that cannot be made is a run-time failure (1), whatever the
// command; a bad command line (an empty file name) a usage error (2), before anything is computed.
TEST(CliConventions, AnOutputThatCannotBeMadeIsARunTimeFailure) {
    const auto frames = runCli({"render", "crawler:carpet", "--frames", "/proc/crawlerlab-x", "--steps", "1"});
    EXPECT_EQ(frames.exitCode, 1) << frames.err.toStdString();
    EXPECT_TRUE(frames.err.contains("crawlerlab-cli render: --frames /proc/crawlerlab-x: "))
        << frames.err.toStdString();
    const auto results = runProgram("crawlerlab-cli", {"experiment", "-", "--out", "/proc/crawlerlab-xx"},
                                    R"({"name": "x", "steps": 5, "seeds": 1,
        "environment": {"plugin": "gridworld", "parameters": {"world": "preset:flat"}},
        "algorithm": {"plugin": "valueiteration", "parameters": {}}})");
    EXPECT_EQ(results.exitCode, 1) << results.err.toStdString();
    EXPECT_TRUE(results.err.contains("--out /proc/crawlerlab-xx: ")) << results.err.toStdString();
    const auto empty = runCli({"tabulate", "crawler:snow", "--out", ""});
    EXPECT_EQ(empty.exitCode, 2);
    EXPECT_TRUE(empty.err.startsWith("crawlerlab-cli tabulate: --out: the value is empty")) << empty.err.toStdString();
    // A world that did not reach standard output is not reported as written.
    QProcess full;
    full.setStandardOutputFile(QStringLiteral("/dev/full"));
    const auto tabulated = runCliIn(full, {"tabulate", "crawler:snow", "--out", "-"});
    EXPECT_EQ(tabulated.exitCode, 1);
    EXPECT_FALSE(tabulated.err.contains("written to")) << tabulated.err.toStdString();
}

// What is wrong is named as the user wrote it: a file name that is not UTF-8 (Qt would read it as another name,
// "No such file"), a crawler that does not exist (not the preset it would be looked up as), a number with a space.
TEST(CliConventions, MessagesNameWhatTheUserWrote) {
    QProcess shell;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("LANGUAGE", "en");
    shell.setProcessEnvironment(env);
    shell.start("/bin/sh", {"-c", "exec \"$0\" solve \"$(printf 'caf\\351.world.json')\"",
                            CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"});
    ASSERT_TRUE(shell.waitForFinished(30000));
    EXPECT_EQ(shell.exitCode(), 2);
    const QString said = QString::fromUtf8(shell.readAllStandardError());
    EXPECT_TRUE(said.contains("crawlerlab-cli: argument 2 (caf")) << said.toStdString();
    EXPECT_TRUE(said.contains("is not UTF-8 text")) << said.toStdString();

    const auto crawler = runCli({"learn", "crawler:nosuch", "--steps", "5"}, {"LANGUAGE=en"});
    EXPECT_EQ(crawler.exitCode, 2);
    EXPECT_TRUE(crawler.err.startsWith("crawlerlab-cli learn: crawler:nosuch: unknown crawler"))
        << crawler.err.toStdString();
    EXPECT_EQ(runCli({"learn", "crawler:sutton-3.5", "--steps", "5", "--quiet"}).exitCode, 0);  // a preset's table

    const auto spaced = runCli({"solve", "preset:flat", "--gamma", " 0.5"}, {"LANGUAGE=en"});
    EXPECT_EQ(spaced.exitCode, 2);
    EXPECT_EQ(spaced.err, "crawlerlab-cli solve: --gamma: expected a number, got \" 0.5\"\n");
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
        {{"--speed", ""}, "--speed: the value is empty"},
        {{"--elf"}, "unknown or incomplete argument --elf"},
        {{"--frobnicate", "1"}, "unknown argument --frobnicate"},
    };
    for (const auto& c : bad) {
        const auto r = runProgram("crawlerlab-vcrawler", c.args);
        EXPECT_EQ(r.exitCode, 2) << c.says;
        EXPECT_TRUE(r.err.startsWith(QString("crawlerlab-vcrawler: ") + c.says)) << r.err.toStdString();
        EXPECT_TRUE(r.err.contains("usage: crawlerlab-vcrawler")) << c.says;
    }
    // Options that the help does not promise, or that contradict each other.
    const struct {
        QStringList args;
        const char* says;
    } refused[] = {
        {{"--seed", "0x10"}, "--seed 0x10: wants a whole number"},
        {{"--seed", "1e3"}, "--seed 1e3: wants a whole number"},
        {{"--seconds", "0"}, "--seconds 0: wants seconds greater than 0"},
        {{"--payload", "3"}, "--payload: only the lab robot (--robot lab) carries a load"},
        {{"--pty", "/tmp/crawlerlab-same", "--programmer-pty", "/tmp/crawlerlab-same"},
         "--pty and --programmer-pty /tmp/crawlerlab-same: the two terminals want two paths"},
    };
    for (const auto& c : refused) {
        const auto r = runProgram("crawlerlab-vcrawler", c.args);
        EXPECT_EQ(r.exitCode, 2) << c.says;
        EXPECT_TRUE(r.err.startsWith(QString("crawlerlab-vcrawler: ") + c.says)) << r.err.toStdString();
    }
    // A firmware file simavr cannot take is named for what it is (simavr itself says "Success" or crashes).
    QTemporaryDir dir;
    QFile empty(dir.filePath("empty.elf"));
    ASSERT_TRUE(empty.open(QIODevice::WriteOnly));
    empty.close();
    for (const auto& [elf, says] :
         std::vector<std::pair<QString, QString>>{{dir.path(), "is a folder, not a firmware image"},
                                                  {"/dev/null", "is a device or a pipe, not a firmware image"},
                                                  {dir.filePath("empty.elf"), "is empty, not a firmware image"}}) {
        const auto r = runProgram("crawlerlab-vcrawler", {"--elf", elf, "--seconds", "0.01"});
        EXPECT_EQ(r.exitCode, 1) << elf.toStdString();
        EXPECT_EQ(r.err, "crawlerlab-vcrawler: cannot read the firmware " + elf + ": " + says + "\n");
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
        // The NAME line names the program as it is called, and SEE ALSO names the other pages, not this one.
        EXPECT_TRUE(page.contains(".SH NAME\n" + program + " \\- ")) << program.toStdString();
        const QString seeAlso = page.section(".SH \"SEE ALSO\"", 1);
        EXPECT_TRUE(seeAlso.contains(".BR avrdude (1)")) << program.toStdString();
        EXPECT_FALSE(seeAlso.contains(".BR " + program + " (1)")) << program.toStdString();
    }
    // Each command of the CLI is an entry of its own (the longest name once ran into the next command's line).
    const QString cli = QString::fromUtf8(contentOf(CRAWLERLAB_BINARY_DIR "/packaging/man/crawlerlab-cli.1"));
    for (const char* command : {"solve", "evaluate", "learn", "tabulate", "experiment", "robot", "grade"})
        EXPECT_TRUE(cli.contains(QString(".TP\ncrawlerlab\\-cli %1\n").arg(command))) << command;
    // EXIT STATUS is docs/cli.md's table of exit codes, every code with its first words.
    const QString docs = QString::fromUtf8(contentOf(CRAWLERLAB_SOURCE_DIR "/docs/cli.md"));
    const QString table = docs.section("## Exit codes", 1).section("\n## ", 0, 0);
    const QString exitStatus = cli.section(".SH \"EXIT STATUS\"", 1).section(".SH ", 0, 0);
    int codes = 0;
    for (const QRegularExpressionMatch& m : QRegularExpression("\\| ([0-9]) \\| ([a-z -]+)").globalMatch(table)) {
        EXPECT_TRUE(exitStatus.contains(".TP\n.B " + m.captured(1) + "\n" + m.captured(2)))
            << m.captured(1).toStdString() << ": " << exitStatus.toStdString();
        ++codes;
    }
    EXPECT_EQ(codes, 4);
    // crawlerlab-vcrawler's EXIT STATUS is its --help's.
    const QString vcrawler = QString::fromUtf8(contentOf(CRAWLERLAB_BINARY_DIR "/packaging/man/crawlerlab-vcrawler.1"));
    EXPECT_TRUE(vcrawler.section(".SH \"EXIT STATUS\"", 1).startsWith("\n.TP\n.B 0\nstopped (SIGINT, SIGTERM or"))
        << vcrawler.toStdString();
    // The workbench's is its --help's too (docs/cli.md names its codes).
    const QString workbench = QString::fromUtf8(contentOf(CRAWLERLAB_BINARY_DIR "/packaging/man/crawlerlab.1"));
    EXPECT_TRUE(workbench.section(".SH \"EXIT STATUS\"", 1).startsWith("\n.TP\n.B 0\nthe window was closed"))
        << workbench.toStdString();
}
#endif

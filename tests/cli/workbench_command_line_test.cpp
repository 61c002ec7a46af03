// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The workbench's command line beyond the conventions every program keeps (cli_conventions_test.cpp): --help-all
// without a display, empty values, and a --screenshot run that cannot open its world, which must fail rather than
// picture the default world.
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

// The workbench in English, with no display and no platform chosen: what it needs it must choose itself.
QProcessEnvironment withoutDisplay() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    env.insert("LANGUAGE", "en");
    return env;
}

CliResult runWorkbench(const QStringList& args, bool offscreen = true) {
    QProcess p;
    QProcessEnvironment env = withoutDisplay();
    if (offscreen) env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    return runProgramIn(p, QStringLiteral("crawlerlab"), args);
}

}  // namespace

// --help and the manual page list --help-all: it prints the help with Qt's own options and exits, with no
// display and no platform given (it once opened the window and never returned).
TEST(WorkbenchCommandLine, HelpAllPrintsQtsOptionsWithoutADisplay) {
    const CliResult r = runWorkbench({"--help-all"}, false);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.startsWith("Usage: crawlerlab [options] [FILE]")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("--screenshot <DIR>")) << r.out.toStdString();
    // QGuiApplication's options, which only a GUI application lists.
    EXPECT_TRUE(r.out.contains("--platform")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("--reverse")) << r.out.toStdString();
    QProcess full;
    full.setProcessEnvironment(withoutDisplay());
    full.setStandardOutputFile(QStringLiteral("/dev/full"));
    EXPECT_EQ(runProgramIn(full, "crawlerlab", {"--help-all"}).exitCode, 1);
    // --help names the exit codes, for the manual page's EXIT STATUS.
    EXPECT_TRUE(runWorkbench({"--help"}).out.contains("\nExit status:\n  0   the window was closed"));
}

// An empty value is a quoting slip, refused as crawlerlab-cli refuses it (an empty --screenshot ran for good), and
// the workbench reads no world from standard input.
TEST(WorkbenchCommandLine, EmptyValuesAndStdinAreUsageErrors) {
    const QList<QStringList> cases = {{"--screenshot", ""},
                                      {"--world", "", "--screenshot", "/tmp/unused-x"},
                                      {"--language", "", "--version"},
                                      {""},
                                      {"-"}};
    for (const QStringList& args : cases) {
        const CliResult r = runWorkbench(args);
        EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString();
        EXPECT_TRUE(r.err.startsWith("crawlerlab: ")) << r.err.toStdString();
        EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    }
    EXPECT_EQ(runWorkbench({"--screenshot", ""}).err,
              "crawlerlab: --screenshot: the value is empty (an empty name?)\n");
    EXPECT_FALSE(QFile::exists("/tmp/unused-x"));
}

// Pictures of the default world would pass for the world asked for: a --screenshot run whose world or FILE cannot
// be opened says why, writes nothing and exits 2; the window started with such a world says it on stderr too.
TEST(WorkbenchCommandLine, AScreenshotRunWithAWorldThatCannotBeOpenedFails) {
    QTemporaryDir dir;
    const QString missing = dir.filePath("missing.world.json");
    CliResult r = runWorkbench({"--screenshot", dir.filePath("a"), missing});
    EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
    // Qt may say something of its own first (no XDG_RUNTIME_DIR): the line is the program's.
    EXPECT_TRUE(r.err.contains("crawlerlab: " + missing + ": cannot open the file")) << r.err.toStdString();
    r = runWorkbench({"--screenshot", dir.filePath("b"), "--world", "preset:nope"});
    EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("crawlerlab: preset:nope: unknown preset")) << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    EXPECT_FALSE(QDir(dir.filePath("a")).exists());
    EXPECT_FALSE(QDir(dir.filePath("b")).exists());

    // The window itself: its stderr names the preset as soon as it is up.
    QProcess window;
    QProcessEnvironment env = withoutDisplay();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("XDG_CONFIG_HOME", dir.filePath("config"));  // no stored layout or language of the user's
    window.setProcessEnvironment(env);
    window.setReadChannel(QProcess::StandardError);
    window.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab"), {"--world", "preset:nope"});
    QByteArray said;
    while (!said.contains("unknown preset") && window.waitForReadyRead(30000)) said += window.readAllStandardError();
    said += window.readAllStandardError();
    window.kill();
    window.waitForFinished();
    EXPECT_TRUE(said.contains("crawlerlab: preset:nope: unknown preset")) << said.toStdString();
}

// A disk that takes no file (RLIMIT_FSIZE 0, SIGXFSZ ignored): the first picture fails, and the folders the run
// made for its pictures are removed again rather than left empty.
TEST(WorkbenchCommandLine, ScreenshotsThatCannotBeWrittenLeaveNoFolderBehind) {
    QTemporaryDir dir;
    QProcess p;
    QProcessEnvironment env = withoutDisplay();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.setChildProcessModifier([] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit none = {0, 0};
        setrlimit(RLIMIT_FSIZE, &none);
    });
    const CliResult r = runProgramIn(p, QStringLiteral("crawlerlab"), {"--screenshot", dir.filePath("new/shots")});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("crawlerlab: cannot write " + dir.filePath("new/shots/"))) << r.err.toStdString();
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("new")));
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What of the grader an agent can reach. The grader runs, as a teacher's would, in a terminal (a pseudo-terminal
// that is its controlling terminal) and in a folder of the teacher's; tests/grading/data/probes_the_grader.py
// notes what it finds and puts a FIFO and a link where the grader's outputs go.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "tests/cli/cli_runner.h"

namespace crawlerlab::testing {
namespace {

#ifdef CRAWLERLAB_WITH_PYTHON_AGENT  // the python plugin is built only with Python's development files
QByteArray contentOf(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(cannot read)");
}

TEST(GradingReach, TheAgentHasNoTerminalNoFolderOfTheGradersAndCannotRedirectItsOutputs) {
    QTemporaryDir dir;
    const QString notes = dir.filePath(QStringLiteral("notes"));
    const QString submissions = dir.filePath(QStringLiteral("submissions"));
    ASSERT_TRUE(QDir().mkdir(notes) && QDir().mkdir(submissions));
    ASSERT_TRUE(QFile::copy(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/data/probes_the_grader.py"),
                            submissions + QStringLiteral("/probe.py")));
    const QString victim = dir.filePath(QStringLiteral("victim.txt"));
    QFile v(victim);
    ASSERT_TRUE(v.open(QIODevice::WriteOnly) && v.write("untouched") == 9);
    v.close();
    // Relative, as a teacher types them: the agent runs in a folder of its own, where they name nothing.
    const QString summary = dir.filePath(QStringLiteral("points.csv"));
    const QString junit = dir.filePath(QStringLiteral("grades.xml"));

    const int terminal = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    ASSERT_GE(terminal, 0);
    ASSERT_EQ(::grantpt(terminal), 0);
    ASSERT_EQ(::unlockpt(terminal), 0);
    const QByteArray side = ::ptsname(terminal);
    QProcess p;
    p.setWorkingDirectory(dir.path());
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("PYTHONPATH"), QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/agents"));
    env.insert(QStringLiteral("PROBE_NOTES"), notes);
    env.insert(QStringLiteral("PROBE_OUTPUTS"), summary + QLatin1Char(':') + junit);
    env.insert(QStringLiteral("PROBE_VICTIM"), victim);
    env.insert(QStringLiteral("PROBE_TERMINAL"), QString::fromLocal8Bit(side));
    p.setProcessEnvironment(env);
    // The grader leads a session whose controlling terminal is the pseudo-terminal, as a login shell's job does.
    p.setChildProcessModifier([side] {
        ::setsid();
        const int fd = ::open(side.constData(), O_RDWR);
        if (fd >= 0) ::close(fd);
    });
    p.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
            {QStringLiteral("grade"), QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/data/probe.assignment.json"),
             QStringLiteral("--submissions"), QStringLiteral("submissions"), QStringLiteral("--summary"),
             QStringLiteral("points.csv"), QStringLiteral("--junit"), QStringLiteral("grades.xml")});
    p.closeWriteChannel();
    const bool finished = p.waitForFinished(60000);
    if (!finished) p.kill(), p.waitForFinished();
    char seen[4096];
    ::fcntl(terminal, F_SETFL, O_NONBLOCK);
    const ssize_t n = ::read(terminal, seen, sizeof seen);
    ::close(terminal);
    ASSERT_TRUE(finished) << "the grader hung on the FIFO put in its output's place";
    EXPECT_EQ(p.exitCode(), 3) << p.readAllStandardError().toStdString();  // the zero values fail
    EXPECT_FALSE(n > 0 && QByteArray(seen, static_cast<qsizetype>(n)).contains("FAKE"));

    const QStringList found = QDir(notes).entryList(QDir::Files);
    ASSERT_EQ(found.size(), 2);  // one worker for each test
    QList<QByteArray> hashes;
    for (const QString& name : found) {
        const QList<QByteArray> lines = contentOf(QDir(notes).filePath(name)).split('\n');
        ASSERT_GE(lines.size(), 4);
        // No controlling terminal (the worker leads a session of its own), and no terminal by its name (an empty
        // folder covers /dev/pts).
        EXPECT_EQ(lines[0].toStdString(), "terminal ENXIO ENOENT");
        EXPECT_EQ(lines[1].toStdString(), "folder [] True");  // an empty working folder of the worker's, $PWD too
        hashes << lines[2];
        // Its /proc is its PID namespace's: the namespace's init and the agent, no grader to read the command
        // line of.
        EXPECT_EQ(lines[3].toStdString(), "processes 2");
    }
    // The hash salt is fixed for every worker: a grade does not change when it is run again.
    EXPECT_EQ(hashes[0], hashes[1]);

    // Both outputs are regular files with the grader's content; the link's target is untouched.
    struct stat st {};
    ASSERT_EQ(::lstat(QFile::encodeName(summary).constData(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    EXPECT_TRUE(contentOf(summary).startsWith("submission,points,max_points,percent,values,values again\n"))
        << contentOf(summary).toStdString();
    ASSERT_EQ(::lstat(QFile::encodeName(junit).constData(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    EXPECT_TRUE(contentOf(junit).contains("<testsuites")) << contentOf(junit).toStdString();
    EXPECT_EQ(contentOf(victim), "untouched");
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 3);  // no temporary file left
}
#endif

}  // namespace
}  // namespace crawlerlab::testing

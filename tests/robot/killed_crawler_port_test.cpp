// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// A killed crawlerlab-vcrawler's port leads to no other robot, not even in the moment between the crawler's death
// and the removal of its link: Linux frees a pseudo-terminal's number only when both of its ends are closed, and
// the crawler's link-removing child keeps the slave end open until the link is gone. Before that, a host that
// closed its end after the kill and reconnected through the link in that moment (long on a loaded machine)
// reached whichever program had just been given the number: another test's robot answered for the dead one.
#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <string>
#include <vector>

#include "tests/robot/virtual_crawler_process.h"

namespace crawlerlab::testing {
namespace {

/** The one child process of `parent` (from /proc/<pid>/stat), or -1. */
pid_t onlyChildOf(qint64 parent) {
    pid_t found = -1;
    int count = 0;
    for (const QString& entry : QDir("/proc").entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        bool number = false;
        const pid_t pid = entry.toInt(&number);
        if (!number) continue;
        QFile stat("/proc/" + entry + "/stat");
        if (!stat.open(QIODevice::ReadOnly)) continue;
        // "pid (comm) state ppid ...": comm may hold spaces, so read after its closing parenthesis.
        const QByteArray line = stat.readAll();
        const QList<QByteArray> fields = line.mid(line.lastIndexOf(')') + 2).split(' ');
        if (fields.size() > 1 && fields[1].toLongLong() == parent) {
            found = pid;
            ++count;
        }
    }
    return count == 1 ? found : -1;
}

/** Resumes a stopped process whatever way the test ends, so that no stopped process is left behind. */
struct Resume {
    pid_t pid;
    ~Resume() {
        if (pid > 0) kill(pid, SIGCONT);
    }
};

TEST(VirtualCrawlerPort, AKilledCrawlersNumberIsGivenToNobodyWhileItsLinkIsThere) {
    VirtualCrawler dead({"--speed", "max"});
    ASSERT_TRUE(dead.start());
    char target[128] = {};
    ASSERT_GT(readlink(QFile::encodeName(dead.port).constData(), target, sizeof target - 1), 0);
    // The link-removing child, stopped: the link stays for as long as this test needs (the moment made long).
    const pid_t remover = onlyChildOf(dead.process.processId());
    ASSERT_GT(remover, 0) << "crawlerlab-vcrawler has no link-removing child";
    ASSERT_EQ(kill(remover, SIGSTOP), 0);
    const Resume resume{remover};
    dead.process.kill();
    ASSERT_TRUE(dead.process.waitForFinished(10000));

    // The next programs ask for terminals (the lowest free number comes first): none may get the dead one's.
    std::vector<int> fds;
    for (int i = 0; i < 8; ++i) {
        int master = -1, slave = -1;
        char name[128] = {};
        ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
        fds.push_back(master);
        fds.push_back(slave);
        EXPECT_STRNE(name, target) << "the dead crawler's link " << dead.port.toStdString()
                                   << " leads to a new terminal";
    }
    EXPECT_FALSE(QFileInfo::exists(dead.port)) << "the dead crawler's link leads to " << target;
    for (const int fd : fds) close(fd);

    // Let go: the child removes the link, then frees the number.
    kill(remover, SIGCONT);
    QElapsedTimer t;
    t.start();
    while (VirtualCrawler::present(dead.port) && t.elapsed() < 10000) QThread::msleep(5);
    EXPECT_FALSE(VirtualCrawler::present(dead.port));
}

// Closing the terminal a crawler was started from hangs up its whole process group, the link-removing child with
// it. The crawler itself dies of the hang-up; the child ignores it and still removes the link.
TEST(VirtualCrawlerPort, AHangUpOfTheCrawlersWholeGroupLeavesNoLink) {
    VirtualCrawler crawler({"--speed", "max"});
    ASSERT_TRUE(crawler.start());
    const pid_t remover = onlyChildOf(crawler.process.processId());
    ASSERT_GT(remover, 0) << "crawlerlab-vcrawler has no link-removing child";
    ASSERT_EQ(kill(remover, SIGHUP), 0);  // the child first: it must outlive the crawler
    ASSERT_EQ(kill(static_cast<pid_t>(crawler.process.processId()), SIGHUP), 0);
    ASSERT_TRUE(crawler.process.waitForFinished(10000));
    QElapsedTimer t;
    t.start();
    while (VirtualCrawler::present(crawler.port) && t.elapsed() < 10000) QThread::msleep(5);
    EXPECT_FALSE(VirtualCrawler::present(crawler.port)) << "the hung-up crawler's link is still there";
}

}  // namespace
}  // namespace crawlerlab::testing

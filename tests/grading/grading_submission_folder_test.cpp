// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Which file of a folder of submissions is whose agent, and that an entry which cannot be graded still gets its
// row with the reason.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <map>

#include "app/grading/submission_folder.h"

namespace crawlerlab::grading {
namespace {

void touch(const QString& path) {
    QDir().mkpath(QFileInfo(path).path());
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
}

TEST(GradingSubmissionFolder, AFoldersAgentIsAgentPyOrItsOnlyAgentFile) {
    QTemporaryDir dir;
    const QString d = dir.path() + QLatin1Char('/');
    touch(d + "alice/agent.py");
    touch(d + "alice/util.py");  // a helper module beside the agent
    touch(d + "bob/solution.py");
    touch(d + "carol/one.py");
    touch(d + "carol/two.py");
    touch(d + "dave/agent.py");
    touch(d + "dave/agent.so");
    QDir().mkpath(d + "erin");
    touch(d + "notes.txt");  // not a submission: no row
    touch(d + "frank.py");
    touch(d + "UPPER.PY");
    ASSERT_TRUE(QFile::link(d + "nowhere.py", d + "dangling.py"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(d + "fifo.py").constData(), 0600), 0);

    std::map<QString, Submission> rows;
    for (const Submission& s : submissionsIn(dir.path())) rows[s.label] = s;
    ASSERT_EQ(rows.size(), 9u);
    EXPECT_EQ(rows["alice"].file, d + "alice/agent.py");
    EXPECT_EQ(rows["alice"].problem, QString());
    EXPECT_EQ(rows["bob"].file, d + "bob/solution.py");
    EXPECT_EQ(rows["bob"].problem, QString());
    EXPECT_TRUE(
        rows["carol"].problem.startsWith(QStringLiteral("2 agent files in the folder and none is named agent.py")))
        << rows["carol"].problem.toStdString();
    EXPECT_TRUE(rows["dave"].problem.startsWith(QStringLiteral("both agent.py and agent.so")));
    EXPECT_EQ(rows["erin"].problem, QStringLiteral("no agent file (.py or .so) in the folder"));
    EXPECT_EQ(rows["frank.py"].problem, QString());
    EXPECT_EQ(rows["UPPER.PY"].problem, QStringLiteral("the name ends in .PY; agent files end in .py or .so"));
    EXPECT_TRUE(rows["dangling.py"].problem.startsWith(QStringLiteral("a link to ")))
        << rows["dangling.py"].problem.toStdString();
    EXPECT_TRUE(rows["fifo.py"].problem.startsWith(QStringLiteral("not a regular file")));
}

}  // namespace
}  // namespace crawlerlab::grading

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Which file of a folder of submissions is whose agent, that an entry which cannot be graded still gets its row
// with the reason, and that its name in the summary CSV is never run as a spreadsheet's formula.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <map>

#include "app/grading/grade_report.h"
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

TEST(GradingSubmissionFolder, ANameThatIsNotUtf8GetsItsRowEscaped) {
    QTemporaryDir dir;
    const QByteArray d = QFile::encodeName(dir.path()) + '/';
    // Latin-1 names, as an old archive tool leaves them: a file, and a folder with an agent in it.
    const int fd = ::open((d + "M\xfcller.py").constData(), O_WRONLY | O_CREAT, 0600);
    ASSERT_GE(fd, 0);
    ::close(fd);
    ASSERT_EQ(::mkdir((d + "J\xf6rg").constData(), 0700), 0);
    ASSERT_EQ(::mkdir((d + "\xc3\xa9mile").constData(), 0700), 0);  // valid UTF-8: graded as usual
    touch(dir.path() + QStringLiteral("/\u00e9mile/agent.py"));
    ::close(::open((d + "notes\xff.txt").constData(), O_WRONLY | O_CREAT, 0600));  // not an agent: no row

    std::map<QString, Submission> rows;
    for (const Submission& s : submissionsIn(dir.path())) rows[s.label] = s;
    ASSERT_EQ(rows.size(), 3u);
    const QString why = QStringLiteral("the name is not valid UTF-8, so it cannot be graded; rename it");
    EXPECT_EQ(rows[QStringLiteral("M\\xfcller.py")].problem, why);
    EXPECT_EQ(rows[QStringLiteral("J\\xf6rg")].problem, why);
    EXPECT_EQ(rows[QStringLiteral("\u00e9mile")].problem, QString());
}

TEST(GradingSubmissionFolder, ANameASpreadsheetWouldRunIsDefusedInTheSummary) {
    Assignment a;
    a.tests.push_back(GradingTest{});
    a.tests[0].name = QStringLiteral("t");
    std::vector<GradeReport> reports;
    for (const char* name : {"=1+1.py", "+a.py", "-a.py", "@a.py", "\t=1+1.py", "\r=1+1.py", "a=1.py"}) {
        GradeReport r;
        r.submission = QString::fromUtf8(name);
        r.tests.push_back({QStringLiteral("t"), QStringLiteral("values"), 1, true, {}, {}, 0});
        reports.push_back(r);
    }
    // The carriage return also quotes the field, as a line break does.
    EXPECT_EQ(summaryCsv(a, reports).toStdString(),
              "submission,points,max_points,percent,t\n'=1+1.py,1,1,100.0,1\n'+a.py,1,1,100.0,1\n'-a.py,1,1,100.0,1\n"
              "'@a.py,1,1,100.0,1\n'\t=1+1.py,1,1,100.0,1\n\"'\r=1+1.py\",1,1,100.0,1\na=1.py,1,1,100.0,1\n");
}

}  // namespace
}  // namespace crawlerlab::grading

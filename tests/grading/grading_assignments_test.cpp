// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The shipped assignments (assignments/): each reference solution scores 100 %, and each broken one loses
// exactly the tests its mistake must fail — and keeps the others, so the points say what is wrong. The value
// iteration run grades a folder of submissions at once and checks the summary CSV and the JUnit XML it writes.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include "tests/cli/cli_runner.h"

namespace crawlerlab::testing {
namespace {

QString assignment(const char* name) {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/assignments/%1.assignment.json").arg(QLatin1String(name));
}

[[maybe_unused]] QString pythonSolution(const char* name) {
    return QStringLiteral(CRAWLERLAB_SOURCE_DIR "/tests/grading/solutions/%1.py").arg(QLatin1String(name));
}

QString pluginSolution(const char* name) {
    return QStringLiteral(CRAWLERLAB_SOLUTION_DIR "/libcrawlerlab_solution_%1.so").arg(QLatin1String(name));
}

// The names of the tests a report failed.
QStringList failedTests(const QJsonObject& report) {
    QStringList names;
    for (const QJsonValue& t : report.value("tests").toArray())
        if (!t.toObject().value("passed").toBool()) names << t.toObject().value("name").toString();
    return names;
}

QMap<QString, QJsonObject> reportsOf(const CliResult& r) {
    QMap<QString, QJsonObject> reports;
    for (const QString& line : r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        const QJsonObject o = QJsonDocument::fromJson(line.toUtf8()).object();
        reports[o.value("submission").toString()] = o;
    }
    return reports;
}

QJsonObject gradeOne(const char* assignmentName, const QString& algorithm) {
    const CliResult r = runCli({"grade", assignment(assignmentName), "--algorithm", algorithm, "--json"});
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 3) << r.err.toStdString();
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

// Copies `from` to `folder/name` (a student's file in a submissions folder).
void submit(const QString& folder, const QString& name, const QString& from) {
    ASSERT_TRUE(QFile::copy(from, QDir(folder).filePath(name))) << from.toStdString();
}

TEST(GradingAssignments, ValueIterationSolutionsLoseWhatTheirMistakesCost) {
    QTemporaryDir dir;
    const QString submissions = dir.filePath(QStringLiteral("submissions"));
    ASSERT_TRUE(QDir().mkpath(submissions + QStringLiteral("/erin")));  // a student folder with nothing in it
    submit(submissions, QStringLiteral("alice.so"), pluginSolution("value_iteration"));
    submit(submissions, QStringLiteral("bob.so"), pluginSolution("value_iteration_off_by_one"));
    submit(submissions, QStringLiteral("carol.so"), pluginSolution("value_iteration_gamma_ignored"));
    submit(submissions, QStringLiteral("dave.so"), pluginSolution("value_iteration_first_tie_only"));
    const QString csv = dir.filePath(QStringLiteral("points.csv")), xml = dir.filePath(QStringLiteral("junit.xml"));
    const CliResult r = runCli({"grade", assignment("value_iteration"), "--submissions", submissions, "--json",
                                "--summary", csv, "--junit", xml});
    EXPECT_EQ(r.exitCode, 3) << r.err.toStdString();
    const QMap<QString, QJsonObject> reports = reportsOf(r);
    ASSERT_EQ(reports.keys(), (QStringList{"alice.so", "bob.so", "carol.so", "dave.so", "erin"}));
    EXPECT_EQ(reports["alice.so"].value("points").toDouble(), 9);
    EXPECT_EQ(failedTests(reports["alice.so"]), QStringList());
    // One sweep fewer: only the tests after a fixed number of sweeps see it.
    EXPECT_EQ(reports["bob.so"].value("points").toDouble(), 5);
    EXPECT_EQ(failedTests(reports["bob.so"]), (QStringList{"three synchronous sweeps", "three in-place sweeps"}));
    // No discount: every value at γ < 1 is off; Sutton's grid (γ = 1) and the greedy policy of the slippery
    // random world (the same shortest ways to the goals) are right all the same.
    EXPECT_EQ(reports["carol.so"].value("points").toDouble(), 2);
    EXPECT_EQ(failedTests(reports["carol.so"]),
              (QStringList{"three synchronous sweeps", "three in-place sweeps", "converged values",
                           "converged values at a short horizon"}));
    EXPECT_EQ(reports["dave.so"].value("points").toDouble(), 8);
    EXPECT_EQ(failedTests(reports["dave.so"]), QStringList{"every optimal action on Sutton's grid"});
    EXPECT_EQ(reports["erin"].value("points").toDouble(), 0);
    EXPECT_EQ(reports["erin"].value("tests").toArray().first().toObject().value("reason").toString(),
              QStringLiteral("no agent file (.py or .so) in the folder"));

    QFile summary(csv);
    ASSERT_TRUE(summary.open(QIODevice::ReadOnly));
    const QStringList rows = QString::fromUtf8(summary.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(rows.size(), 6);
    EXPECT_EQ(rows[0], QStringLiteral("submission,points,max_points,percent,three synchronous sweeps,three in-place "
                                      "sweeps,converged values,converged values at a short horizon,every optimal "
                                      "action on Sutton's grid,an optimal greedy policy"));
    EXPECT_EQ(rows[1], QStringLiteral("alice.so,9,9,100.0,2,2,2,1,1,1"));
    EXPECT_EQ(rows[2], QStringLiteral("bob.so,5,9,55.6,0,0,2,1,1,1"));
    EXPECT_EQ(rows[5], QStringLiteral("erin,0,9,0.0,0,0,0,0,0,0"));

    // The JUnit XML read back: a suite per submission, a case per test, a failure in each failed case.
    QFile junit(xml);
    ASSERT_TRUE(junit.open(QIODevice::ReadOnly));
    QXmlStreamReader x(&junit);
    int suites = 0, cases = 0, failures = 0, suiteCases = 0, suiteFailures = 0;
    QMap<QString, int> failuresBySuite;
    QString suite;
    while (!x.atEnd()) {
        x.readNext();
        if (x.isStartElement() && x.name() == QLatin1String("testsuites")) {
            EXPECT_EQ(x.attributes().value("tests").toInt(), 30);
            EXPECT_EQ(x.attributes().value("failures").toInt(), 2 + 4 + 1 + 6);
        } else if (x.isStartElement() && x.name() == QLatin1String("testsuite")) {
            ++suites;
            suite = x.attributes().value("name").toString();
            EXPECT_EQ(x.attributes().value("tests").toInt(), 6);
            suiteFailures = x.attributes().value("failures").toInt();
            suiteCases = 0;
        } else if (x.isEndElement() && x.name() == QLatin1String("testsuite")) {
            EXPECT_EQ(suiteCases, 6);
            EXPECT_EQ(failuresBySuite.value(suite), suiteFailures) << suite.toStdString();
        } else if (x.isStartElement() && x.name() == QLatin1String("testcase")) {
            ++cases;
            ++suiteCases;
            EXPECT_FALSE(x.attributes().value("name").isEmpty());
        } else if (x.isStartElement() && x.name() == QLatin1String("failure")) {
            ++failures;
            ++failuresBySuite[suite];
            EXPECT_FALSE(x.attributes().value("message").isEmpty());
        }
    }
    EXPECT_FALSE(x.hasError()) << x.errorString().toStdString();
    EXPECT_EQ(suites, 5);
    EXPECT_EQ(cases, 30);
    EXPECT_EQ(failures, 13);
    EXPECT_EQ(failuresBySuite.value(QStringLiteral("Value iteration: dave.so")), 1);
}

TEST(GradingAssignments, PolicyEvaluationSolutionsLoseWhatTheirMistakesCost) {
    const QJsonObject reference = gradeOne("policy_evaluation", pluginSolution("policy_evaluation"));
    EXPECT_EQ(reference.value("points").toDouble(), 6);
    const QJsonObject offByOne = gradeOne("policy_evaluation", pluginSolution("policy_evaluation_off_by_one"));
    EXPECT_EQ(offByOne.value("points").toDouble(), 3);
    EXPECT_EQ(failedTests(offByOne), (QStringList{"Figure 4.1 after two sweeps", "four in-place sweeps"}));
    const QJsonObject noDiscount = gradeOne("policy_evaluation", pluginSolution("policy_evaluation_gamma_ignored"));
    EXPECT_EQ(noDiscount.value("points").toDouble(), 2);
    EXPECT_EQ(failedTests(noDiscount),
              (QStringList{"Sutton and Barto's Figure 3.2", "four in-place sweeps", "converged on a random world"}));
}

#ifdef CRAWLERLAB_WITH_PYTHON_AGENT  // the python plugin is built only with Python's development files
TEST(GradingAssignments, QLearningFindsTheCliffsEdgeAndTheFarGoal) {
    const QJsonObject reference = gradeOne("q_learning", pythonSolution("q_learning"));
    EXPECT_EQ(reference.value("points").toDouble(), 6) << failedTests(reference).join(", ").toStdString();
    // Both find the cliff's edge, which is the shortest path whatever the discount and which the optimistic start
    // (every Q is 0, every move costs 1) finds without exploring; the corridor's far goal needs both.
    for (const char* broken : {"q_learning_without_exploration", "q_learning_gamma_ignored"}) {
        const QJsonObject report = gradeOne("q_learning", pythonSolution(broken));
        EXPECT_EQ(report.value("points").toDouble(), 4) << broken;
        EXPECT_EQ(failedTests(report), QStringList{"the far goal, found by exploring, worth it at gamma 0.99"})
            << broken;
    }
}

TEST(GradingAssignments, SarsaKeepsAwayFromTheEdgeAndQLearningDoesNot) {
    const QJsonObject reference = gradeOne("sarsa_cliff", pythonSolution("sarsa"));
    EXPECT_EQ(reference.value("points").toDouble(), 4) << failedTests(reference).join(", ").toStdString();
    const QJsonObject withMax = gradeOne("sarsa_cliff", pythonSolution("sarsa_with_max"));
    EXPECT_EQ(withMax.value("points").toDouble(), 1);
    EXPECT_EQ(failedTests(withMax), QStringList{"a safe path after 500 episodes"});
    // The first failing seed, and the command that shows its run.
    EXPECT_EQ(withMax.value("tests").toArray().first().toObject().value("reproduce").toString(),
              QStringLiteral("world preset:cliff, agent seed 1: crawlerlab-cli learn preset:cliff --algorithm ") +
                  pythonSolution("sarsa_with_max") +
                  QStringLiteral(" --seed 1 --episodes 500 --gamma 1 --set alpha=0.5,epsilon=0.1"));
}

TEST(GradingAssignments, TheCrawlerNeedsExploration) {
    const QJsonObject reference = gradeOne("exploration", pythonSolution("q_learning"));
    EXPECT_EQ(reference.value("points").toDouble(), 4) << failedTests(reference).join(", ").toStdString();
    const QJsonObject greedy = gradeOne("exploration", pythonSolution("q_learning_without_exploration"));
    EXPECT_EQ(greedy.value("points").toDouble(), 1);
    EXPECT_EQ(failedTests(greedy), QStringList{"a better gait than the first one found"});
}

#endif

}  // namespace
}  // namespace crawlerlab::testing

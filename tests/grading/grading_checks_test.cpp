// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The checks on hand-made results: what passes, what fails, and the reason each failure gives. The cliff's
// returns (13 steps along the edge, −13; the safe path over the top row, −17) are Sutton and Barto's, Example 6.6.
#include "app/grading/grading_checks.h"

#include <gtest/gtest.h>

#include "app/grading/grade_report.h"
#include "sdk/planning.h"
#include "sdk/world_file.h"

namespace crawlerlab::grading {
namespace {

using core::ActionMask;

GradingTest testOn(const char* world, CheckKind check, core::Value gamma) {
    GradingTest t;
    t.name = QStringLiteral("t");
    t.check = check;
    QString error;
    t.world.world = *loadWorld(QString::fromLatin1(world), &error);
    t.world.text = QString::fromLatin1(world);
    t.gamma = gamma;
    return t;
}

RunResult planned(const GradingTest& t) {
    core::PlannerOptions o;
    o.gamma = *t.gamma;
    o.theta = 1e-6f;
    const PlanReport p = planWorld(t.world.world, o);
    RunResult r;
    r.values.assign(p.values.begin(), p.values.end());
    r.policy.assign(p.policy.begin(), p.policy.end());
    r.actionsDigest = QStringLiteral("1");
    return r;
}

// The cliff's greedy path: up from the start, along row `row` to the last column, down to the goal.
RunResult cliffPath(const GradingTest& t, int row) {
    RunResult r = planned(t);
    const World& w = t.world.world;
    for (int c = 0; c < w.cols; ++c) {
        for (int rr = row; rr < 3; ++rr) r.policy[static_cast<size_t>(w.stateAt(rr, c))] = core::actionBit(1);
        r.policy[static_cast<size_t>(w.stateAt(row, c))] = core::actionBit(c + 1 < w.cols ? 3 : 1);
    }
    for (int rr = row; rr < 3; ++rr) r.policy[static_cast<size_t>(w.stateAt(rr + 1, 0))] = core::actionBit(0);
    for (int rr = row; rr < 3; ++rr) r.policy[static_cast<size_t>(w.stateAt(rr, w.cols - 1))] = core::actionBit(1);
    return r;
}

TEST(GradingChecks, ValuesPassWithinTheToleranceAndNameTheWorstCell) {
    GradingTest t = testOn("preset:sutton-4.1", CheckKind::Values, 0.9f);
    RunResult r = planned(t);
    EXPECT_TRUE(judge(t, {r}).passed);
    r.values[5] += 0.0005;  // within 1e-3
    EXPECT_TRUE(judge(t, {r}).passed);
    r.values[6] += 0.5;
    r.values[7] -= 0.01;
    const Verdict v = judge(t, {r});
    EXPECT_FALSE(v.passed);
    EXPECT_TRUE(v.reason.startsWith(QStringLiteral("V(1,2) = "))) << v.reason.toStdString();
    EXPECT_TRUE(v.reason.endsWith(QStringLiteral("2 of the values are off"))) << v.reason.toStdString();
    r.values[6] = std::nan("");
    EXPECT_FALSE(judge(t, {r}).passed);
}

TEST(GradingChecks, ValuesAfterSomeSweepsAreThePlannersAfterAsMany) {
    GradingTest t = testOn("preset:sutton-4.1", CheckKind::Values, 1.0f);
    t.backup = core::Backup::RandomPolicy;
    t.plannerSweeps = 1;
    RunResult r = planned(t);
    // After one synchronous sweep of the random policy from V = 0, every non-terminal cell holds −1 (Figure 4.1, k =
    // 1).
    for (size_t s = 0; s < r.values.size(); ++s) r.values[s] = (s == 0 || s == 15) ? 0 : -1;
    EXPECT_TRUE(judge(t, {r}).passed) << judge(t, {r}).reason.toStdString();
    t.plannerSweeps = 2;
    EXPECT_FALSE(judge(t, {r}).passed);
}

TEST(GradingChecks, APolicyMayListAnyOptimalActionAndAllWhenAsked) {
    GradingTest t = testOn("preset:sutton-4.1", CheckKind::Policy, 1.0f);
    RunResult r = planned(t);
    EXPECT_TRUE(judge(t, {r}).passed) << judge(t, {r}).reason.toStdString();
    t.allTies = true;
    EXPECT_TRUE(judge(t, {r}).passed);
    // (1,1) is two steps from the corner at (0,0): up and left are both optimal. Only one of them is listed.
    r.policy[5] = core::actionBit(0);
    EXPECT_FALSE(judge(t, {r}).passed);
    EXPECT_TRUE(judge(t, {r}).reason.contains(QStringLiteral("every tie is expected")));
    t.allTies = false;
    EXPECT_TRUE(judge(t, {r}).passed);
    r.policy[5] = core::actionBit(3);  // right, away from the corner
    const Verdict v = judge(t, {r});
    EXPECT_FALSE(v.passed);
    EXPECT_EQ(v.reason.left(36), QStringLiteral("in (1,1) the policy takes right, wor"));
    r.policy[5] = 0xF0;  // no action's bit at all: said so, not "takes none"
    EXPECT_EQ(judge(t, {r}).reason, QStringLiteral("in (1,1) the policy's action mask is 240, which holds bits that "
                                                   "name no action (the four actions are the bits 1, 2, 4, 8)"));
    r.policy[5] = 0;
    EXPECT_EQ(judge(t, {r}).reason, QStringLiteral("the policy has no action in (1,1)"));
}

TEST(GradingChecks, TheCliffsGreedyPathIsOptimalAlongTheEdgeOnly) {
    GradingTest t = testOn("preset:cliff", CheckKind::Learning, 1.0f);
    t.optimalPath = true;
    EXPECT_TRUE(judge(t, {cliffPath(t, 2)}).passed) << judge(t, {cliffPath(t, 2)}).reason.toStdString();
    const Verdict safe = judge(t, {cliffPath(t, 0)});
    EXPECT_FALSE(safe.passed);
    EXPECT_EQ(
        safe.reason,
        QStringLiteral("the greedy path from the start returns -17.0000 in 17 steps; the optimal return is -13.0000"));
    // SARSA's task: a path that keeps away from the edge.
    t.optimalPath = false;
    t.maxReturn = -14;
    EXPECT_TRUE(judge(t, {cliffPath(t, 0)}).passed);
    EXPECT_FALSE(judge(t, {cliffPath(t, 2)}).passed);
    // A path that steps into the cliff goes back to the start: a loop.
    RunResult fall = cliffPath(t, 2);
    fall.policy[static_cast<size_t>(t.world.world.stateAt(2, 3))] = core::actionBit(1);
    EXPECT_TRUE(
        judge(t, {fall}).reason.startsWith(QStringLiteral("the greedy path from the start goes round in a loop")));
}

TEST(GradingChecks, SeedsPassAsTheTestRequires) {
    GradingTest t = testOn("preset:cliff", CheckKind::Learning, 1.0f);
    t.optimalPath = true;
    t.seeds = {1, 2, 3};
    const RunResult good = cliffPath(t, 2), safe = cliffPath(t, 0);
    EXPECT_TRUE(judge(t, {good, good, good}).passed);
    const Verdict v = judge(t, {good, safe, good});
    EXPECT_FALSE(v.passed);
    EXPECT_EQ(v.seed, 2u);
    EXPECT_TRUE(v.reason.startsWith(QStringLiteral("2 of 3 seeds passed, 3 needed; seed 2: ")))
        << v.reason.toStdString();
    t.minPassing = 2;
    EXPECT_TRUE(judge(t, {good, safe, good}).passed);
    RunResult failed;
    failed.failure = QStringLiteral("step 3: the agent threw");
    EXPECT_FALSE(judge(t, {good, failed, failed}).passed);
}

TEST(GradingChecks, DeterminismComparesTheMovesAndTheTables) {
    GradingTest t = testOn("preset:cliff", CheckKind::Determinism, 1.0f);
    t.seeds = {7};
    ASSERT_EQ(runRequests(t).size(), 2u);
    RunResult a = planned(t), b = a;
    EXPECT_TRUE(judge(t, {a, b}).passed);
    b.actionsDigest = QStringLiteral("2");
    EXPECT_EQ(judge(t, {a, b}).reason, QStringLiteral("the two runs took different actions"));
    b = a;
    b.values[3] += 1e-6;
    EXPECT_TRUE(judge(t, {a, b}).reason.startsWith(QStringLiteral("the two runs end with different values: V(0,3)")));
}

TEST(GradingChecks, TheCrawlersCycleMustAverageTheOptimalReward) {
    // docs/cli.md: on flat the optimal gait at γ = 0.95 averages 0.4 a step, the short-sighted one at 0.9 0.375.
    GradingTest t = testOn("preset:flat", CheckKind::Cycle, 0.95f);
    t.optimalCycle = true;
    const RunResult best = planned(t);
    EXPECT_TRUE(judge(t, {best}).passed);
    GradingTest shortSighted = testOn("preset:flat", CheckKind::Cycle, 0.9f);
    const Verdict v = judge(t, {planned(shortSighted)});
    EXPECT_FALSE(v.passed);
    EXPECT_EQ(v.reason,
              QStringLiteral("the greedy cycle (8 steps) averages 0.3750 reward a step; expected at least 0.4000"));
    t.optimalCycle = false;
    t.minAverageReward = 0.375;
    EXPECT_TRUE(judge(t, {planned(shortSighted)}).passed);
}

TEST(GradingChecks, TablesThatDoNotFitTheWorldFail) {
    GradingTest t = testOn("preset:cliff", CheckKind::Values, 1.0f);
    RunResult r = planned(t);
    r.values.pop_back();
    EXPECT_EQ(judge(t, {r}).reason, QStringLiteral("the agent's tables do not fit the 4x12 world"));
}

TEST(GradingReportText, ASubmissionsNameStaysOnItsLine) {
    GradeReport r;
    r.assignment = QStringLiteral("A");
    r.submission = QStringLiteral("new\nline\t.py");
    EXPECT_TRUE(reportText(r).startsWith(QStringLiteral("A: grading new\\nline\\t.py\n")))
        << reportText(r).toStdString();
}

}  // namespace
}  // namespace crawlerlab::grading

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What a test is graded against. On a 2x2 grid without a terminal where every move costs 1, k sweeps from V = 0
// at γ = 1 leave every value at exactly −k (each backup adds −1 to a neighbour's −(k−1)), and the converged
// values do not exist: such a values test after k sweeps expects −k, and one to convergence is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "app/grading/grading_checks.h"
#include "app/grading/reference_values.h"
#include "sdk/world_file.h"

namespace crawlerlab::grading {
namespace {

const char kNoTerminal[] = R"({"format": "crawlerlab.world", "version": 1, "name": "noterm", "rows": 2, "cols": 2,
  "edges": "bounce", "slip": 0, "map": ["S.", ".."],
  "rewards": {"up": [[-1, -1], [-1, -1]], "down": [[-1, -1], [-1, -1]], "left": [[-1, -1], [-1, -1]],
              "right": [[-1, -1], [-1, -1]]}})";

GradingTest noTerminalTest(CheckKind check, int sweeps) {
    GradingTest t;
    t.name = QStringLiteral("t");
    t.check = check;
    QString error;
    t.world.world = *parseWorld(QByteArray(kNoTerminal), QStringLiteral("noterm"), &error);
    t.gamma = 1.0f;
    t.plannerSweeps = sweeps;
    return t;
}

RunResult valuesOf(double v) {
    RunResult r;
    r.values.assign(4, v);
    r.policy.assign(4, 1);
    return r;
}

TEST(GradingReference, FixedSweepsAtGammaOneAreTheExactSweeps) {
    for (core::SweepMode mode : {core::SweepMode::Synchronous, core::SweepMode::InPlace}) {
        GradingTest t = noTerminalTest(CheckKind::Values, 3);
        t.sweep = mode;
        const Reference r = referenceOf(t);
        EXPECT_TRUE(r.problem.isEmpty()) << r.problem.toStdString();
        ASSERT_EQ(r.values.size(), 4u);
        for (double v : r.values) EXPECT_EQ(v, -3.0);
        EXPECT_TRUE(judge(t, {valuesOf(-3)}).passed) << judge(t, {valuesOf(-3)}).reason.toStdString();
        EXPECT_FALSE(judge(t, {valuesOf(-1)}).passed);  // what the planner's divergence stop after one sweep held
    }
}

TEST(GradingReference, ValuesThatDoNotConvergeAreTheAssignmentsError) {
    Assignment a;
    a.tests = {noTerminalTest(CheckKind::Values, 3), noTerminalTest(CheckKind::Values, 0)};
    a.tests[1].name = QStringLiteral("converged");
    const QString problem = referenceProblem(a);
    EXPECT_TRUE(problem.startsWith(QStringLiteral("tests[1] \"converged\": at gamma 1 the planner's values diverge")))
        << problem.toStdString();
    // Never graded against values the planner did not reach, even when asked directly.
    const Verdict v = judge(a.tests[1], {valuesOf(-1)});
    EXPECT_FALSE(v.passed);
    EXPECT_TRUE(v.reason.contains(QStringLiteral("cannot reach a terminal"))) << v.reason.toStdString();
    a.tests = {noTerminalTest(CheckKind::Policy, 0)};
    EXPECT_FALSE(referenceProblem(a).isEmpty());
}

TEST(GradingReference, LargeValuesAreComparedAtTheAgentsFloatPrecision) {
    // After 40 000 sweeps every value is −40 000; a float there is exact to 0.004 and a float agent's sweeps round
    // a few times that, so 0.016 off passes at tolerance 0.001 and 0.1 off does not.
    GradingTest t = noTerminalTest(CheckKind::Values, 40000);
    EXPECT_EQ(referenceOf(t).values[0], -40000.0);
    EXPECT_TRUE(judge(t, {valuesOf(-40000 + 0.016)}).passed);
    EXPECT_FALSE(judge(t, {valuesOf(-40000 + 0.1)}).passed);
    const Verdict inf = judge(t, {valuesOf(-HUGE_VAL)});
    EXPECT_TRUE(inf.reason.startsWith(QStringLiteral("V(0,0) = minus infinity, expected -40000.0000")))
        << inf.reason.toStdString();
    EXPECT_TRUE(inf.reason.contains(QStringLiteral("32-bit floats"))) << inf.reason.toStdString();
}

TEST(GradingReference, InfiniteValuesReachTheGraderAsInfinity) {
    RunResult r = valuesOf(HUGE_VAL);
    r.values[1] = -HUGE_VAL;
    r.values[2] = std::nan("");
    std::vector<RunResult> back;
    QString setupError;
    ASSERT_TRUE(resultsFromJson(resultsToJson({r}, QString()), &back, &setupError));
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].values[0], HUGE_VAL);
    EXPECT_EQ(back[0].values[1], -HUGE_VAL);
    EXPECT_TRUE(std::isnan(back[0].values[2]));
    EXPECT_EQ(back[0].values[3], HUGE_VAL);
}

}  // namespace
}  // namespace crawlerlab::grading

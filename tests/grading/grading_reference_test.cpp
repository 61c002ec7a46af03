// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What a test is graded against. On a 2x2 grid without a terminal where every move costs 1, k sweeps from V = 0
// at γ = 1 leave every value at exactly −k (each backup adds −1 to a neighbour's −(k−1)), and the converged
// values do not exist: such a values test after k sweeps expects −k, and one to convergence is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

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

GradingTest episodesOn(const char* map, int rows, int cols) {
    GradingTest t;
    t.name = QStringLiteral("learns");
    t.check = CheckKind::Learning;
    t.episodes = 10;
    t.gamma = 0.9f;
    const QByteArray file = QByteArray(R"({"format": "crawlerlab.world", "version": 1, "name": "w", "rows": )") +
                            QByteArray::number(rows) + R"(, "cols": )" + QByteArray::number(cols) + R"(, "map": )" +
                            map + "}";
    QString error;
    const std::optional<World> w = parseWorld(file, QStringLiteral("w"), &error);
    EXPECT_TRUE(w) << error.toStdString();
    if (w) t.world.world = *w;
    return t;
}

TEST(GradingReference, EpisodesThatCannotEndAreTheAssignmentsError) {
    // The wall parts the start's column from the terminal's: at γ 0.9 the values converge, but no episode ends.
    Assignment a;
    a.tests = {episodesOn(R"(["S#T", ".#."])", 2, 3)};
    EXPECT_EQ(referenceProblem(a), QStringLiteral("tests[0] \"learns\": from the start of w no terminal can be "
                                                  "reached, so no episode ends; choose another world"));
    a.tests[0].episodes = 0;
    a.tests[0].optimalPath = true;  // the greedy path to the end: impossible too
    EXPECT_FALSE(referenceProblem(a).isEmpty());
    a.tests[0].optimalPath = false;
    a.tests[0].steps = 50;  // the run ends after its steps, but its greedy path, which the check follows, cannot
    EXPECT_EQ(referenceProblem(a), QStringLiteral("tests[0] \"learns\": from the start of w no terminal can be "
                                                  "reached, so no episode ends; choose another world"));
    a.tests[0].check = CheckKind::Determinism;  // a number of steps runs anywhere
    EXPECT_EQ(referenceProblem(a), QString());
    // Walled in on every side: the start has no move at all.
    a.tests = {episodesOn(R"(["#.", "S#"])", 2, 2)};
    EXPECT_EQ(referenceProblem(a), QStringLiteral("tests[0] \"learns\": the start state of w has no action to take, "
                                                  "so no episode can run; choose another world"));
    a.tests = {episodesOn(R"(["S.T", ".#."])", 2, 3)};  // the way round is open
    EXPECT_EQ(referenceProblem(a), QString());
}

}  // namespace
}  // namespace crawlerlab::grading

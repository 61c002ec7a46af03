// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a test is graded against: the planner's values on the test's world. A test is only as good as its
// reference, so a reference the planner did not reach (values that diverge at γ = 1 because a state cannot reach
// a terminal, a run that hit the sweep limit, an overflow) is the assignment's error, found before any student
// is graded, never a silent expectation.
#include <QString>
#include <vector>

#include "assignment.h"
#include "sdk/planning.h"

namespace crawlerlab::grading {

struct Reference {
    QString problem;             ///< why the test cannot be graded (the assignment's error); empty when the values hold
    std::vector<double> values;  ///< the expected V(s) of a values check, rows*cols
    PlanReport optimal;          ///< the optimal values and policy, for the checks that need them
};

/**
 * The reference of `test`: for a values check after `sweeps` planner sweeps, exactly that many sweeps from V = 0
 * in double precision (no stop rule, whatever γ); for converged values and for the policy, optimal-path and
 * optimal-cycle checks, the planner run until it converges.
 */
Reference referenceOf(const GradingTest& test);

/** The reference of each of `assignment`'s tests, computed once for all of the submissions. */
std::vector<Reference> referencesOf(const Assignment& assignment);

/** The first of `references` (of `assignment`'s tests) with a problem, as `tests[I] "NAME": PROBLEM`; empty if none. */
QString referenceProblem(const Assignment& assignment, const std::vector<Reference>& references);

/** The first test of `assignment` whose reference has a problem, as "test "NAME": PROBLEM"; empty if none. */
QString referenceProblem(const Assignment& assignment);

/** The discount a test's planner uses: its gamma, or 0.9. */
core::Value plannerGamma(const GradingTest& test);

}  // namespace crawlerlab::grading

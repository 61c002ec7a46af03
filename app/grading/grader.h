// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Grading one submission: every test of an assignment in its own worker process (isolated_run.h), judged by
// grading_checks.h, into a report the CLI prints as text, JSON, JUnit XML or a summary CSV (grade_report.h).
#include <QString>
#include <functional>
#include <vector>

#include "assignment.h"
#include "isolated_run.h"
#include "reference_values.h"

namespace crawlerlab::grading {

struct TestReport {
    QString name;
    QString check;
    double points = 0;  ///< what the test is worth
    bool passed = false;
    QString reason;     ///< why it failed; empty when it passed
    QString reproduce;  ///< the world and the seed of the failure
    double seconds = 0;
};

struct GradeReport {
    QString assignment;  ///< its name
    QString submission;  ///< the agent file
    std::vector<TestReport> tests;
    /// Set when grading stopped at a test the assignment itself makes impossible (a memory limit the agent's
    /// runtime cannot start in): not the student's failure; `tests` holds the tests before it.
    QString assignmentError;

    double earned() const;
    double total() const;
    int failures() const;
};

/**
 * Grades `algorithm` (a plugin file or an agent script) on every test of `assignment`, each in a child process of
 * `worker` (the CLI), against `references` (referencesOf(assignment), computed once for a class; null to compute
 * them here). `progress`, when given, hears of each test as it is done. `alone`: a script that is one of many
 * in its folder (a class's top-level hand-ins) is graded as a copy in a folder of its own, so that it can import
 * no other student's file (the script's folder is first on its import path).
 */
GradeReport grade(const Assignment& assignment, const QString& algorithm, const WorkerCommand& worker,
                  const std::vector<Reference>* references = nullptr,
                  const std::function<void(const TestReport&)>& progress = {}, bool alone = false);

}  // namespace crawlerlab::grading

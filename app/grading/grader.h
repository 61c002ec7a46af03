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

    double earned() const;
    double total() const;
    int failures() const;
};

/**
 * Grades `algorithm` (a plugin file or an agent script) on every test of `assignment`, each in a child process of
 * `worker` (the CLI). `progress`, when given, hears of each test as it is done.
 */
GradeReport grade(const Assignment& assignment, const QString& algorithm, const WorkerCommand& worker,
                  const std::function<void(const TestReport&)>& progress = {});

}  // namespace crawlerlab::grading

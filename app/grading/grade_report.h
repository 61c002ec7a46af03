// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A grading report in the forms its readers take: text for the student (translated), JSON for scripts, JUnit XML
// for learning-management systems and CI, and one CSV row per submission for the teacher's gradebook.
#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <vector>

#include "assignment.h"
#include "grader.h"

namespace crawlerlab::grading {

/** Each test's line (PASS/FAIL, points, name), the reason and reproduction of a failure, and the total. */
QString reportText(const GradeReport& report);

/** {"assignment", "submission", "points", "max_points", "tests": [{name, check, passed, points, max_points,
 *  reason, reproduce, seconds}]}; the keys never change with the language. */
QJsonObject reportJson(const GradeReport& report);

/** One <testsuite> per submission, one <testcase> per test, a <failure> for each failed one. */
QByteArray junitXml(const std::vector<GradeReport>& reports);

/** "submission,points,max_points,percent" and one column of points per test, one row per report. */
QByteArray summaryCsv(const Assignment& assignment, const std::vector<GradeReport>& reports);

}  // namespace crawlerlab::grading

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The grader's outputs (the summary CSV, the JUnit XML) must not replace what it reads: a summary written onto a
// student's file would leave her with nothing to hand in next time, one onto the assignment would lose the
// tests, and two outputs onto one file would keep only one of them.
#include <QString>
#include <vector>

namespace crawlerlab::grading {

struct GradingOutput {
    QString option;  ///< "summary", "junit"
    QString path;    ///< as given; "-" and devices or pipes are never files to compare
};

/**
 * Why one of `outputs` would replace the assignment file, a submission (a file of `submissionsFolder`'s, or
 * anything in a student's folder there), the single `algorithm` file or another output; empty when none would.
 * The paths are compared after links are followed. `submissionsFolder` or `algorithm` may be empty.
 */
QString outputOverlap(const std::vector<GradingOutput>& outputs, const QString& assignment, const QString& algorithm,
                      const QString& submissionsFolder);

}  // namespace crawlerlab::grading

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A folder of submissions (docs/grading.md, "Grading a folder"): each agent file in it (*.py, *.so) is one
// student's, and each subfolder is one student's folder, whose agent is agent.py (or agent.so), or its only .py
// or .so file; the folder's other .py files are helper modules the agent may import. Everything that looks like a
// submission but cannot be graded (a dangling link, a pipe, a file named *.PY, a folder without a clear agent)
// still gets its row, with the reason, so that no student silently goes missing from the summary.
#include <QString>
#include <vector>

namespace crawlerlab::grading {

struct Submission {
    QString label;       ///< the entry's name in the folder: the student
    QString file;        ///< the agent file to grade
    QString problem;     ///< why it cannot be graded; empty when it can
    bool alone = false;  ///< a file directly in the folder, beside the other students' files (grade's `alone`)
};

/** The submissions in `folder`, by name; hidden entries (".name") are left out. */
std::vector<Submission> submissionsIn(const QString& folder);

}  // namespace crawlerlab::grading

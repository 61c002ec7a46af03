// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "output_overlap.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

// Where a path leads once its links are followed, also for a file that does not exist yet (its folder's).
QString resolved(const QString& path) {
    const QFileInfo f(path);
    if (f.exists()) return f.canonicalFilePath();
    const QString folder = QFileInfo(f.absolutePath()).canonicalFilePath();
    return folder.isEmpty() ? f.absoluteFilePath() : QDir(folder).filePath(f.fileName());
}

bool isComparable(const QString& path) {
    if (path.isEmpty() || path == QLatin1String("-")) return false;
    const QFileInfo f(path);
    return !f.exists() || f.isFile();
}

}  // namespace

QString outputOverlap(const std::vector<GradingOutput>& outputs, const QString& assignment, const QString& algorithm,
                      const QString& submissionsFolder) {
    const QString folder = submissionsFolder.isEmpty() ? QString() : resolved(submissionsFolder) + QLatin1Char('/');
    for (size_t i = 0; i < outputs.size(); ++i) {
        const GradingOutput& o = outputs[i];
        if (!isComparable(o.path)) continue;
        const QString target = resolved(o.path);
        const QString prefix = QStringLiteral("--%1 %2: ").arg(o.option, o.path);
        if (target == resolved(assignment)) return prefix + Text::tr("would replace the assignment file");
        if (!algorithm.isEmpty() && target == resolved(algorithm))
            return prefix + Text::tr("would replace the submission being graded");
        if (!folder.isEmpty() && target.startsWith(folder)) {
            const QFileInfo entry(target);
            const QString suffix = entry.suffix().toLower();
            // In a student's folder, or a top-level file named like an agent: a submission, now or next time.
            if (target.mid(folder.size()).contains(QLatin1Char('/')) || suffix == QLatin1String("py") ||
                suffix == QLatin1String("so"))
                return prefix + Text::tr("would replace or join a submission in %1").arg(submissionsFolder);
        }
        for (size_t j = 0; j < i; ++j)
            if (isComparable(outputs[j].path) && resolved(outputs[j].path) == target)
                return prefix + Text::tr("is also --%1's file; give each output its own").arg(outputs[j].option);
    }
    return QString();
}

}  // namespace crawlerlab::grading

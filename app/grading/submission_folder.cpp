// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "submission_folder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

bool looksLikeAgent(const QFileInfo& f) {
    const QString suffix = f.suffix().toLower();
    return suffix == QLatin1String("py") || suffix == QLatin1String("so");
}

// Why an entry named like an agent file cannot be one; empty when it can be graded.
QString fileProblem(const QFileInfo& f) {
    if (f.isSymLink() && !f.exists()) return Text::tr("a link to %1, which does not exist").arg(f.symLinkTarget());
    if (!f.isFile()) return Text::tr("not a regular file (a pipe, a device or a socket)");
    if (f.suffix() != QLatin1String("py") && f.suffix() != QLatin1String("so"))
        return Text::tr("the name ends in .%1; agent files end in .py or .so").arg(f.suffix());
    return QString();
}

// A student's folder: agent.py or agent.so, or else its one agent file; the other .py files are helpers.
Submission folderSubmission(const QFileInfo& folder) {
    Submission s{folder.fileName(), QString(), QString()};
    QStringList agents;
    for (const QFileInfo& g : QDir(folder.filePath()).entryInfoList(QDir::Files | QDir::System, QDir::Name))
        if (looksLikeAgent(g)) agents << g.fileName();
    QStringList named;
    for (const QString& name : {QStringLiteral("agent.py"), QStringLiteral("agent.so")})
        if (agents.contains(name)) named << name;
    QString chosen;
    if (named.size() == 2)
        s.problem = Text::tr("both agent.py and agent.so in the folder; expected one agent");
    else if (named.size() == 1)
        chosen = named.front();
    else if (agents.size() == 1)
        chosen = agents.front();
    else if (agents.isEmpty())
        s.problem = Text::tr("no agent file (.py or .so) in the folder");
    else
        s.problem = Text::tr(
                        "%1 agent files in the folder and none is named agent.py; name the agent agent.py (the "
                        "other .py files are its helper modules)")
                        .arg(agents.size());
    if (!chosen.isEmpty()) {
        const QFileInfo f(QDir(folder.filePath()).filePath(chosen));
        s.file = f.filePath();
        const QString why = fileProblem(f);
        if (!why.isEmpty()) s.problem = chosen + QStringLiteral(": ") + why;
    }
    return s;
}

}  // namespace

std::vector<Submission> submissionsIn(const QString& folder) {
    std::vector<Submission> out;
    const QDir dir(folder);
    // System: FIFOs, sockets and dangling links are listed too, to get their row.
    const QFileInfoList entries =
        dir.entryInfoList(QDir::Files | QDir::Dirs | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
    for (const QFileInfo& f : entries) {
        if (f.isDir())
            out.push_back(folderSubmission(f));
        else if (looksLikeAgent(f))
            out.push_back({f.fileName(), f.filePath(), fileProblem(f)});
    }
    return out;
}

}  // namespace crawlerlab::grading

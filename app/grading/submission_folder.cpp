// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "submission_folder.h"

#include <dirent.h>
#include <sys/stat.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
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

// A name as the folder holds it, with each byte that is not part of valid UTF-8 shown as \xNN.
QString escapedName(const QByteArray& bytes) {
    QString out;
    qsizetype i = 0;
    while (i < bytes.size()) {
        // The longest valid UTF-8 prefix of at most 4 bytes: one character, or an invalid byte.
        qsizetype length = 0;
        for (qsizetype n = 1; n <= 4 && i + n <= bytes.size() && length == 0; ++n) {
            const QByteArray piece = bytes.mid(i, n);
            if (QString::fromUtf8(piece).toUtf8() == piece) length = n;
        }
        if (length == 0) {
            out += QStringLiteral("\\x%1").arg(static_cast<unsigned char>(bytes[i]), 2, 16, QLatin1Char('0'));
            ++i;
        } else {
            out += QString::fromUtf8(bytes.mid(i, length));
            i += length;
        }
    }
    return out;
}

// Qt leaves out the entries whose names are not valid UTF-8 (it could not name them again); each folder, or
// file named like an agent, gets its row here instead, with the reason, so that no hand-in goes unseen.
std::vector<Submission> undecodableEntries(const QString& folder) {
    std::vector<Submission> out;
    const QByteArray path = QFile::encodeName(folder);
    DIR* dir = ::opendir(path.constData());
    if (!dir) return out;
    while (const dirent* entry = ::readdir(dir)) {
        const QByteArray name(entry->d_name);
        if (name.startsWith('.') || QFile::encodeName(QFile::decodeName(name)) == name) continue;
        struct stat st {};
        const bool isDir = ::fstatat(::dirfd(dir), entry->d_name, &st, 0) == 0 && S_ISDIR(st.st_mode);
        const QByteArray lower = name.toLower();
        if (!isDir && !lower.endsWith(".py") && !lower.endsWith(".so")) continue;
        out.push_back(
            {escapedName(name), QString(), Text::tr("the name is not valid UTF-8, so it cannot be graded; rename it")});
    }
    ::closedir(dir);
    return out;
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
            out.push_back({f.fileName(), f.filePath(), fileProblem(f), true});
    }
    for (Submission& s : undecodableEntries(folder)) out.push_back(std::move(s));
    return out;
}

}  // namespace crawlerlab::grading

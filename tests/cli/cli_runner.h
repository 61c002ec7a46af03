// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Runs the built crawlerlab-cli as a user would and captures what it prints.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace crawlerlab::testing {

struct CliResult {
    int exitCode = -1;
    QString out;
    QString err;
    QJsonObject json() const { return QJsonDocument::fromJson(out.toUtf8()).object(); }
};

/** Runs crawlerlab-cli in `p` (set up by the caller: environment, child modifier) and collects its result. */
inline CliResult runCliIn(QProcess& p, const QStringList& args) {
    p.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"), args);
    p.waitForFinished(120000);
    CliResult r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

inline CliResult runCli(const QStringList& args, const QStringList& environment = {}) {
    QProcess p;
    if (!environment.isEmpty()) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const QString& pair : environment) env.insert(pair.section('=', 0, 0), pair.section('=', 1));
        p.setProcessEnvironment(env);
    }
    return runCliIn(p, args);
}

}  // namespace crawlerlab::testing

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

/**
 * Runs the built `program` (crawlerlab-cli, crawlerlab-vcrawler, ...) in `p` (set up by the caller: environment,
 * child modifier), writes `input` to its standard input and closes it, and collects its result.
 */
inline CliResult runProgramIn(QProcess& p, const QString& program, const QStringList& args,
                              const QByteArray& input = {}) {
    p.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/") + program, args);
    p.waitForStarted();
    p.write(input);
    p.closeWriteChannel();
    p.waitForFinished(120000);
    CliResult r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/** Runs crawlerlab-cli in `p` (set up by the caller: environment, child modifier) and collects its result. */
inline CliResult runCliIn(QProcess& p, const QStringList& args) {
    return runProgramIn(p, QStringLiteral("crawlerlab-cli"), args);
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

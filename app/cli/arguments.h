// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A small, strict command-line reader: `command POSITIONAL... --option VALUE --flag`.
// Unknown options, missing values and bad numbers are errors with a one-line reason.
#include <QMap>
#include <QSet>
#include <QString>
#include <QStringList>
#include <stdexcept>

namespace crawlerlab::cli {

/** Thrown for a bad command line; main() prints the message and exits 2. */
struct UsageError : std::runtime_error {
    explicit UsageError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

/**
 * Thrown when a well-formed command cannot complete: an output that cannot be written, a run that a plugin or
 * the stepper stopped. main() prints the message and exits 1 (docs/cli.md, "Exit codes").
 */
struct RunFailure : std::runtime_error {
    explicit RunFailure(const QString& message) : std::runtime_error(message.toStdString()) {}
};

class Arguments {
public:
    /** `valued` options take a value, `flags` do not. */
    Arguments(const QStringList& args, const QSet<QString>& valued, const QSet<QString>& flags);

    const QStringList& positional() const { return positional_; }
    bool has(const QString& option) const { return values_.contains(option) || flags_.contains(option); }
    QString text(const QString& option, const QString& fallback = QString()) const;

    /** The option as a number in [low, high]; `fallback` when absent. */
    double number(const QString& option, double fallback, double low, double high) const;
    long long integer(const QString& option, long long fallback, long long low, long long high) const;

private:
    QStringList positional_;
    QMap<QString, QString> values_;
    QSet<QString> flags_;
};

}  // namespace crawlerlab::cli

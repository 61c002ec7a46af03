// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "arguments.h"

#include <QCoreApplication>
#include <cmath>

#include "sdk/number_text.h"

namespace crawlerlab::cli {

Arguments::Arguments(const QStringList& args, const QSet<QString>& valued, const QSet<QString>& flags) {
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        // `--`, as in every Unix program: what follows are names, even one that starts with "--".
        if (a == QLatin1String("--")) {
            positional_ += args.mid(i + 1);
            break;
        }
        if (!a.startsWith("--")) {
            positional_ << a;
            continue;
        }
        QString name = a.mid(2), value;
        const int eq = name.indexOf('=');
        const bool inlineValue = eq >= 0;
        if (inlineValue) {
            value = name.mid(eq + 1);
            name = name.left(eq);
        }
        if (flags.contains(name) && !inlineValue) {
            flags_.insert(name);
        } else if (valued.contains(name)) {
            if (!inlineValue) {
                if (i + 1 >= args.size())
                    throw UsageError(
                        QCoreApplication::translate("CrawlerLabCli", "option --%1 needs a value").arg(name));
                value = args[++i];
            }
            // One check for every file, folder, port and name: an empty one is a quoting slip ("$UNSET"), and
            // an empty path would mean the current folder or loop on nothing.
            if (value.isEmpty())
                throw UsageError(
                    QCoreApplication::translate("CrawlerLabCli", "--%1: the value is empty (an empty file name?)")
                        .arg(name));
            values_[name] = value;
        } else {
            throw UsageError(QCoreApplication::translate("CrawlerLabCli", "unknown option --%1").arg(name));
        }
    }
}

QString Arguments::text(const QString& option, const QString& fallback) const {
    return values_.value(option, fallback);
}

double Arguments::number(const QString& option, double fallback, double low, double high) const {
    if (!values_.contains(option)) return fallback;
    double v = 0;
    if (!readDecimal(values_[option], &v))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: expected a number, got \"%2\"")
                             .arg(option, values_[option]));
    // Shortest round-trip digits: 1.0000001 must not print as 1, which would look in range.
    if (v < low || v > high)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: %2 is out of range [%3, %4]")
                             .arg(option, shortestText(v), shortestText(low), shortestText(high)));
    return v;
}

long long Arguments::integer(const QString& option, long long fallback, long long low, long long high) const {
    if (!values_.contains(option)) return fallback;
    long long v = 0;
    if (!readWholeNumber(values_[option], &v))
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: expected a whole number, got \"%2\"")
                             .arg(option, values_[option]));
    if (v < low || v > high)
        throw UsageError(QCoreApplication::translate("CrawlerLabCli", "--%1: %2 is out of range [%3, %4]")
                             .arg(option)
                             .arg(v)
                             .arg(low)
                             .arg(high));
    return v;
}

}  // namespace crawlerlab::cli

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "grade_report.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QLocale>
#include <QXmlStreamWriter>

#include "sdk/number_text.h"

namespace crawlerlab::grading {

namespace {

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Grading)
};

QString points(double p) {
    return shortestText(p);
}

// A CSV field: quoted when it holds a separator, a quote or a line break; a leading = + - @ tab or carriage
// return (OWASP's list) is defused so that a spreadsheet never runs a file name as a formula.
QString csvField(QString text) {
    if (!text.isEmpty() && QStringLiteral("=+-@\t\r").contains(text.front())) text.prepend(QLatin1Char('\''));
    if (text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) || text.contains(QLatin1Char('\n')) ||
        text.contains(QLatin1Char('\r')))
        text = QLatin1Char('"') + text.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
    return text;
}

QString indented(const QString& text) {
    QString out = text;
    return QStringLiteral("      ") + out.replace(QLatin1Char('\n'), QStringLiteral("\n      "));
}

// A submission's name on its one line of the report: a line break or tab in a file name is shown as \n, \t.
QString oneLine(QString name) {
    return name.replace(QLatin1Char('\n'), QStringLiteral("\\n"))
        .replace(QLatin1Char('\r'), QStringLiteral("\\r"))
        .replace(QLatin1Char('\t'), QStringLiteral("\\t"));
}

}  // namespace

QString reportText(const GradeReport& report) {
    QString text = Text::tr("%1: grading %2\n").arg(report.assignment, oneLine(report.submission));
    for (const TestReport& t : report.tests) {
        text += QStringLiteral("%1  %2/%3  %4\n")
                    .arg(t.passed ? Text::tr("PASS") : Text::tr("FAIL"), points(t.passed ? t.points : 0),
                         points(t.points), t.name);
        if (t.passed) continue;
        text += indented(t.reason) + QLatin1Char('\n');
        // A submission that could not be run (a folder without an agent file) has nothing to reproduce.
        if (!t.reproduce.isEmpty()) text += indented(Text::tr("to reproduce: %1").arg(t.reproduce)) + QLatin1Char('\n');
    }
    const double total = report.total();
    text += Text::tr("total: %1 of %2 points (%3 %), %4 of %5 tests passed\n")
                .arg(points(report.earned()), points(total))
                .arg(QLocale().toString(total > 0 ? 100.0 * report.earned() / total : 0.0, 'f', 1))
                .arg(static_cast<int>(report.tests.size()) - report.failures())
                .arg(report.tests.size());
    return text;
}

QJsonObject reportJson(const GradeReport& report) {
    QJsonArray tests;
    for (const TestReport& t : report.tests)
        tests.append(QJsonObject{{"name", t.name},
                                 {"check", t.check},
                                 {"passed", t.passed},
                                 {"points", t.passed ? t.points : 0.0},
                                 {"max_points", t.points},
                                 {"reason", t.reason},
                                 {"reproduce", t.reproduce},
                                 {"seconds", t.seconds}});
    return QJsonObject{{"assignment", report.assignment},
                       {"submission", report.submission},
                       {"points", report.earned()},
                       {"max_points", report.total()},
                       {"tests", tests}};
}

QByteArray junitXml(const std::vector<GradeReport>& reports) {
    QByteArray xml;
    QXmlStreamWriter w(&xml);
    w.setAutoFormatting(true);
    w.writeStartDocument();
    w.writeStartElement(QStringLiteral("testsuites"));
    int tests = 0, failures = 0;
    for (const GradeReport& r : reports) {
        tests += static_cast<int>(r.tests.size());
        failures += r.failures();
    }
    w.writeAttribute(QStringLiteral("tests"), QString::number(tests));
    w.writeAttribute(QStringLiteral("failures"), QString::number(failures));
    for (const GradeReport& r : reports) {
        double seconds = 0;
        for (const TestReport& t : r.tests) seconds += t.seconds;
        w.writeStartElement(QStringLiteral("testsuite"));
        w.writeAttribute(QStringLiteral("name"),
                         r.assignment + QStringLiteral(": ") + QFileInfo(r.submission).fileName());
        w.writeAttribute(QStringLiteral("tests"), QString::number(r.tests.size()));
        w.writeAttribute(QStringLiteral("failures"), QString::number(r.failures()));
        w.writeAttribute(QStringLiteral("errors"), QStringLiteral("0"));
        w.writeAttribute(QStringLiteral("time"), QString::number(seconds, 'f', 3));
        w.writeStartElement(QStringLiteral("properties"));
        for (const auto& [name, value] :
             {std::pair{QStringLiteral("points"), r.earned()}, std::pair{QStringLiteral("max_points"), r.total()}}) {
            w.writeStartElement(QStringLiteral("property"));
            w.writeAttribute(QStringLiteral("name"), name);
            w.writeAttribute(QStringLiteral("value"), points(value));
            w.writeEndElement();
        }
        w.writeEndElement();
        for (const TestReport& t : r.tests) {
            w.writeStartElement(QStringLiteral("testcase"));
            w.writeAttribute(QStringLiteral("name"), t.name);
            w.writeAttribute(QStringLiteral("classname"), r.assignment);
            w.writeAttribute(QStringLiteral("time"), QString::number(t.seconds, 'f', 3));
            if (!t.passed) {
                w.writeStartElement(QStringLiteral("failure"));
                w.writeAttribute(QStringLiteral("message"), t.reason.section(QLatin1Char('\n'), 0, 0));
                w.writeAttribute(QStringLiteral("type"), t.check);
                w.writeCharacters(t.reproduce.isEmpty() ? t.reason : t.reason + QLatin1Char('\n') + t.reproduce);
                w.writeEndElement();
            }
            w.writeEndElement();
        }
        w.writeEndElement();
    }
    w.writeEndElement();
    w.writeEndDocument();
    return xml;
}

QByteArray summaryCsv(const Assignment& assignment, const std::vector<GradeReport>& reports) {
    QStringList header{QStringLiteral("submission"), QStringLiteral("points"), QStringLiteral("max_points"),
                       QStringLiteral("percent")};
    for (const GradingTest& t : assignment.tests) header << csvField(t.name);
    QString csv = header.join(QLatin1Char(',')) + QLatin1Char('\n');
    for (const GradeReport& r : reports) {
        const double total = r.total();
        QStringList row{csvField(r.submission), points(r.earned()), points(total),
                        QString::number(total > 0 ? 100.0 * r.earned() / total : 0.0, 'f', 1)};
        for (const TestReport& t : r.tests) row << points(t.passed ? t.points : 0);
        csv += row.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return csv.toUtf8();
}

}  // namespace crawlerlab::grading

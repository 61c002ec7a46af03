// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// parseAssignment(): the assignment format (docs/grading.md). Unknown keys are errors, and so is a key that the
// test's check does not read, since a teacher who misspells "tolerance" or puts it on the wrong check would
// otherwise grade with a default they did not mean. Every error is "FILE: tests[i] "NAME": KEY: what was
// expected, got what".
#include "assignment.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <cmath>

#include "sdk/input_file.h"
#include "sdk/json_duplicate_keys.h"
#include "sdk/number_text.h"
#include "sdk/world_file.h"

namespace crawlerlab::grading {

namespace {

const qint64 kMaxFileBytes = 16 * 1024 * 1024;
const int kMaxTests = 1000;

// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(Assignment)
};

// How an error quotes a value: "x" (shortened), 3.5, true, null, an array, an object.
QString describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::String: {
        QString s = v.toString();
        if (s.size() > 40) s = s.left(40) + QStringLiteral("...");
        return QLatin1Char('"') + s + QLatin1Char('"');
    }
    case QJsonValue::Double: return shortestText(v.toDouble());
    case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Array:
        return v.toArray().isEmpty() ? Text::tr("an empty list") : Text::tr("a list of %1").arg(v.toArray().size());
    case QJsonValue::Object: return Text::tr("an object");
    default: return Text::tr("nothing");
    }
}

const QStringList kCommonKeys = {"name",     "points", "check", "world",       "gamma",      "parameters",     "steps",
                                 "episodes", "seed",   "seeds", "min_passing", "time_limit", "memory_limit_mb"};

QStringList checkKeys(CheckKind kind) {
    switch (kind) {
    case CheckKind::Values: return {"tolerance", "planner"};
    case CheckKind::Policy: return {"tolerance", "ties"};
    case CheckKind::Determinism: return {};
    case CheckKind::Learning: return {"tolerance", "path", "min_return", "max_return"};
    case CheckKind::Cycle: return {"tolerance", "min_average_reward"};
    }
    return {};
}

class Reader {
public:
    Reader(const QString& source, const QString& folder) : source_(source), folder_(folder) {}

    QString error;
    QString where;  // "tests[2] "name": " while a test is read

    bool fail(const QString& key, const QString& what) {
        if (error.isEmpty()) error = source_ + QStringLiteral(": ") + where + key + QStringLiteral(": ") + what;
        return false;
    }

    bool number(const QJsonObject& o, const QString& key, double low, double high, double* out,
                const QString& prefix = QString()) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined()) return true;
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < low || v.toDouble() > high)
            return fail(prefix + key, Text::tr("expected a number from %1 to %2, got %3")
                                          .arg(shortestText(low), shortestText(high), describe(v)));
        *out = v.toDouble();
        return true;
    }

    bool integer(const QJsonValue& v, const QString& key, double low, double high, long long* out) {
        const double d = v.toDouble();
        if (!v.isDouble() || d != std::floor(d) || d < low || d > high)
            return fail(key, Text::tr("expected an integer from %1 to %2, got %3")
                                 .arg(shortestText(low), shortestText(high), describe(v)));
        *out = static_cast<long long>(d);
        return true;
    }

    // `prefix` names the object the key is in ("planner."), for the message.
    bool choice(const QJsonObject& o, const QString& key, const QStringList& choices, QString* out,
                const QString& prefix = QString()) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined()) return true;
        if (!v.isString() || !choices.contains(v.toString()))
            return fail(prefix + key,
                        Text::tr("expected one of %1, got %2").arg(choices.join(QStringLiteral(", ")), describe(v)));
        *out = v.toString();
        return true;
    }

    bool knownKeys(const QJsonObject& o, const QString& prefix, const QStringList& known, const QString& why) {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!known.contains(it.key()))
                return fail(prefix + it.key(),
                            why.isEmpty()
                                ? Text::tr("unknown key (expected one of %1)").arg(known.join(QStringLiteral(", ")))
                                : why);
        return true;
    }

    bool world(const QJsonValue& v, TestWorld* out);
    bool randomWorld(const QJsonObject& o, TestWorld* out);
    bool seeds(const QJsonObject& o, GradingTest* t);
    bool parameters(const QJsonObject& o, GradingTest* t);
    bool test(const QJsonObject& o, GradingTest* t);

private:
    QString source_;
    QString folder_;
};

// A name is printed in reports, CSV headers and XML: it must print as it reads, and be text at all (JSON's \ud800
// alone decodes to half a character, which no XML file can hold).
bool printableName(Reader& rd, const QString& name) {
    if (!name.isValidUtf16())
        return rd.fail(QStringLiteral("name"),
                       Text::tr("the text holds a lone surrogate escape (such as \\ud800), which is no character"));
    for (const QChar c : name)
        if (c.category() == QChar::Other_Control || c.category() == QChar::Other_Format)
            return rd.fail(QStringLiteral("name"), Text::tr("the name holds a control or formatting character (U+%1)")
                                                       .arg(c.unicode(), 4, 16, QLatin1Char('0')));
    return true;
}

bool Reader::world(const QJsonValue& v, TestWorld* out) {
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        if (!knownKeys(o, QStringLiteral("world."), {"random"}, QString())) return false;
        if (!o.value(QLatin1String("random")).isObject())
            return fail(QStringLiteral("world.random"),
                        Text::tr("expected an object, got ") + describe(o.value("random")));
        return randomWorld(o.value(QLatin1String("random")).toObject(), out);
    }
    if (!v.isString() || v.toString().isEmpty())
        return fail(QStringLiteral("world"),
                    Text::tr("expected preset:NAME, a world file or {\"random\": {...}}, got %1").arg(describe(v)));
    const QString text = v.toString();
    const bool preset = text.startsWith(QLatin1String("preset:"));
    const QString path = preset ? text : QDir(folder_).filePath(text);
    QString why;
    std::optional<World> w = loadWorld(path, &why);
    if (!w) return fail(QStringLiteral("world"), why);
    out->world = std::move(*w);
    out->text = text;
    out->cliWorld = preset ? text : QDir::cleanPath(path);
    return true;
}

bool Reader::randomWorld(const QJsonObject& o, TestWorld* out) {
    const QString p = QStringLiteral("world.random.");
    if (!knownKeys(o, p, {"seed", "rows", "cols", "slip", "walls", "terminals", "cliffs"}, QString())) return false;
    RandomWorldSpec spec;
    long long n = 0;
    const auto field = [&](const char* key, double high, int* slot) {
        if (!o.contains(QLatin1String(key))) return true;
        if (!integer(o.value(QLatin1String(key)), p + QLatin1String(key), 0, high, &n)) return false;
        *slot = static_cast<int>(n);
        return true;
    };
    if (!o.contains(QLatin1String("seed")))
        return fail(p + QStringLiteral("seed"), Text::tr("missing (the world's seed)"));
    if (!integer(o.value(QLatin1String("seed")), p + QStringLiteral("seed"), 0, 4294967295.0, &n)) return false;
    spec.seed = static_cast<uint32_t>(n);
    if (!field("rows", 64, &spec.rows) || !field("cols", 64, &spec.cols) || !field("walls", 4096, &spec.walls) ||
        !field("terminals", 4096, &spec.terminals) || !field("cliffs", 4096, &spec.cliffs))
        return false;
    double slip = 0;
    if (!number(o, QStringLiteral("slip"), 0, 1, &slip, p)) return false;
    spec.slip = static_cast<core::Value>(slip);
    const QString problem = randomWorldProblem(spec);
    if (!problem.isEmpty()) return fail(QStringLiteral("world.random"), problem);
    out->world = crawlerlab::randomWorld(spec);
    out->text = randomWorldText(spec);
    out->random = spec;
    return true;
}

bool Reader::seeds(const QJsonObject& o, GradingTest* t) {
    if (o.contains(QLatin1String("seed")) && o.contains(QLatin1String("seeds")))
        return fail(QStringLiteral("seeds"), Text::tr("give seed or seeds, not both"));
    long long n = 0;
    if (o.contains(QLatin1String("seed"))) {
        if (!integer(o.value(QLatin1String("seed")), QStringLiteral("seed"), 0, 4294967295.0, &n)) return false;
        t->seeds = {static_cast<uint32_t>(n)};
    }
    const QJsonValue v = o.value(QLatin1String("seeds"));
    if (v.isDouble()) {  // a count: seeds 1 to N
        if (!integer(v, QStringLiteral("seeds"), 1, 1000, &n)) return false;
        t->seeds.clear();
        for (long long s = 1; s <= n; ++s) t->seeds.push_back(static_cast<uint32_t>(s));
    } else if (!v.isUndefined()) {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.isEmpty() || a.size() > 1000)
            return fail(QStringLiteral("seeds"),
                        Text::tr("expected a count or a list of 1 to 1000 seeds, got %1").arg(describe(v)));
        t->seeds.clear();
        for (int i = 0; i < a.size(); ++i) {
            if (!integer(a[i], QStringLiteral("seeds[%1]").arg(i), 0, 4294967295.0, &n)) return false;
            // A seed twice would run the same run twice, and count it twice towards min_passing.
            for (uint32_t seen : t->seeds)
                if (seen == static_cast<uint32_t>(n))
                    return fail(QStringLiteral("seeds[%1]").arg(i), Text::tr("the seed %1 is listed twice").arg(n));
            t->seeds.push_back(static_cast<uint32_t>(n));
        }
    }
    if (!o.contains(QLatin1String("min_passing"))) return true;
    if (!integer(o.value(QLatin1String("min_passing")), QStringLiteral("min_passing"), 1,
                 static_cast<double>(t->seeds.size()), &n))
        return false;
    t->minPassing = static_cast<int>(n);
    return true;
}

bool Reader::parameters(const QJsonObject& o, GradingTest* t) {
    const QJsonValue v = o.value(QLatin1String("parameters"));
    if (v.isUndefined()) return true;
    if (!v.isObject()) return fail(QStringLiteral("parameters"), Text::tr("expected an object, got ") + describe(v));
    const QJsonObject p = v.toObject();
    for (auto it = p.begin(); it != p.end(); ++it) {
        const QString key = QStringLiteral("parameters.") + it.key();
        if (it.key() == QLatin1String("gamma"))
            return fail(key, Text::tr("give gamma beside parameters: the planner and the agent share it"));
        switch (it.value().type()) {
        case QJsonValue::Double: t->parameters[it.key()] = shortestText(it.value().toDouble()); break;
        case QJsonValue::String: t->parameters[it.key()] = it.value().toString(); break;
        case QJsonValue::Bool:
            t->parameters[it.key()] = it.value().toBool() ? QStringLiteral("true") : QStringLiteral("false");
            break;
        default: return fail(key, Text::tr("expected a number, a string or true/false, got ") + describe(it.value()));
        }
    }
    return true;
}

bool Reader::test(const QJsonObject& o, GradingTest* t) {
    const QStringList checks = {"values", "policy", "determinism", "learning", "cycle"};
    QString check;
    if (!o.contains(QLatin1String("check")))
        return fail(QStringLiteral("check"), Text::tr("missing (one of %1)").arg(checks.join(QStringLiteral(", "))));
    if (!choice(o, QStringLiteral("check"), checks, &check)) return false;
    t->check = static_cast<CheckKind>(checks.indexOf(check));
    const QStringList own = checkKeys(t->check);
    QStringList known = kCommonKeys + own;
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            return fail(it.key(), Text::tr("not a key of a %1 test (its keys: %2)")
                                      .arg(check, (kCommonKeys + own).join(QStringLiteral(", "))));
    if (!number(o, QStringLiteral("points"), 0, 1e6, &t->points)) return false;
    if (!(t->points > 0))
        return fail(QStringLiteral("points"),
                    Text::tr("expected a number above 0, got %1").arg(describe(o.value("points"))));
    if (!o.contains(QLatin1String("world"))) return fail(QStringLiteral("world"), Text::tr("missing"));
    if (!world(o.value(QLatin1String("world")), &t->world)) return false;
    if (o.contains(QLatin1String("gamma"))) {
        double g = 0;
        if (!number(o, QStringLiteral("gamma"), 0, 1, &g)) return false;
        t->gamma = static_cast<core::Value>(g);
    }
    const bool plans = t->check == CheckKind::Values || t->check == CheckKind::Policy ||
                       (t->check == CheckKind::Learning && o.value("path") == QJsonValue("optimal")) ||
                       (t->check == CheckKind::Cycle && o.value("min_average_reward") == QJsonValue("optimal"));
    if (plans && !t->gamma) return fail(QStringLiteral("gamma"), Text::tr("missing (the planner's discount, 0 to 1)"));
    if (!parameters(o, t)) return false;
    if (o.contains(QLatin1String("steps")) && o.contains(QLatin1String("episodes")))
        return fail(QStringLiteral("episodes"), Text::tr("give steps or episodes, not both"));
    if (o.contains(QLatin1String("steps")) &&
        !integer(o.value(QLatin1String("steps")), QStringLiteral("steps"), 0, 1e9, &t->steps))
        return false;
    if (o.contains(QLatin1String("episodes"))) {
        if (!integer(o.value(QLatin1String("episodes")), QStringLiteral("episodes"), 1, 1e8, &t->episodes))
            return false;
        if (!t->world.world.endsEpisodes())
            return fail(QStringLiteral("episodes"),
                        Text::tr("%1 has no terminal cell and no dead end, so an episode never ends; use steps")
                            .arg(t->world.text));
    }
    if (!seeds(o, t)) return false;
    double d = t->tolerance;
    if (!number(o, QStringLiteral("tolerance"), 0, 1e9, &d)) return false;
    t->tolerance = static_cast<core::Value>(d);
    if (!number(o, QStringLiteral("time_limit"), 0.1, 3600, &t->timeLimit)) return false;
    d = t->memoryLimitMb;
    if (!number(o, QStringLiteral("memory_limit_mb"), 64, 65536, &d)) return false;
    t->memoryLimitMb = static_cast<int>(d);

    if (o.value(QLatin1String("planner")).isObject()) {
        const QJsonObject p = o.value(QLatin1String("planner")).toObject();
        if (!knownKeys(p, QStringLiteral("planner."), {"backup", "sweep", "sweeps"}, QString())) return false;
        QString backup = QStringLiteral("optimal"), sweep = QStringLiteral("sync");
        if (!choice(p, QStringLiteral("backup"), {"optimal", "random"}, &backup, QStringLiteral("planner.")))
            return false;
        if (!choice(p, QStringLiteral("sweep"), {"sync", "inplace"}, &sweep, QStringLiteral("planner."))) return false;
        t->backup = backup == QLatin1String("random") ? core::Backup::RandomPolicy : core::Backup::Optimal;
        t->sweep = sweep == QLatin1String("inplace") ? core::SweepMode::InPlace : core::SweepMode::Synchronous;
        long long n = 0;
        if (p.contains(QLatin1String("sweeps"))) {
            if (!integer(p.value(QLatin1String("sweeps")), QStringLiteral("planner.sweeps"), 1, 100000, &n))
                return false;
            t->plannerSweeps = static_cast<int>(n);
        }
    } else if (o.contains(QLatin1String("planner"))) {
        return fail(QStringLiteral("planner"), Text::tr("expected an object, got ") + describe(o.value("planner")));
    }
    QString ties = QStringLiteral("any");
    if (!choice(o, QStringLiteral("ties"), {"any", "all"}, &ties)) return false;
    t->allTies = ties == QLatin1String("all");

    if (t->check == CheckKind::Learning) {
        QString path;
        if (!choice(o, QStringLiteral("path"), {"optimal"}, &path)) return false;
        t->optimalPath = !path.isEmpty();
        double r = 0;
        if (o.contains(QLatin1String("min_return"))) {
            if (!number(o, QStringLiteral("min_return"), -1e30, 1e30, &r)) return false;
            t->minReturn = r;
        }
        if (o.contains(QLatin1String("max_return"))) {
            if (!number(o, QStringLiteral("max_return"), -1e30, 1e30, &r)) return false;
            t->maxReturn = r;
        }
        if (t->minReturn && t->maxReturn && *t->minReturn > *t->maxReturn)
            return fail(QStringLiteral("max_return"),
                        Text::tr("below min_return (%1): no return could pass").arg(shortestText(*t->minReturn)));
        if (!t->optimalPath && !t->minReturn && !t->maxReturn)
            return fail(QStringLiteral("path"),
                        Text::tr("a learning test needs path \"optimal\", min_return or max_return"));
    }
    if (t->check == CheckKind::Cycle) {
        const QJsonValue v = o.value(QLatin1String("min_average_reward"));
        if (v == QJsonValue(QStringLiteral("optimal"))) {
            t->optimalCycle = true;
        } else if (v.isDouble() && std::isfinite(v.toDouble())) {
            t->minAverageReward = v.toDouble();
        } else {
            return fail(QStringLiteral("min_average_reward"),
                        Text::tr("expected a number or \"optimal\", got %1").arg(describe(v)));
        }
    }
    return true;
}

}  // namespace

QString checkName(CheckKind kind) {
    const char* const names[] = {"values", "policy", "determinism", "learning", "cycle"};
    return QLatin1String(names[static_cast<int>(kind)]);
}

double Assignment::totalPoints() const {
    double sum = 0;
    for (const GradingTest& t : tests) sum += t.points;
    return sum;
}

std::optional<Assignment> parseAssignment(const QByteArray& json, const QString& source, const QString& folder,
                                          QString* error) {
    const auto failed = [&](const QString& message) {
        if (error) *error = message;
        return std::nullopt;
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return failed(
            QStringLiteral("%1: %2 (at byte %3)").arg(source, parseError.errorString()).arg(parseError.offset));
    if (!doc.isObject()) return failed(source + QStringLiteral(": ") + Text::tr("expected a JSON object"));
    const QString duplicate = firstDuplicateKey(json);
    if (!duplicate.isEmpty())
        return failed(source + QStringLiteral(": ") + Text::tr("the key \"%1\" appears twice").arg(duplicate));
    const QJsonObject root = doc.object();
    Reader rd(source, folder);
    if (!rd.knownKeys(root, QString(), {"format", "name", "description", "time_limit", "memory_limit_mb", "tests"},
                      QString()))
        return failed(rd.error);
    if (root.value(QLatin1String("format")) != QJsonValue(QStringLiteral("crawlerlab-assignment-1")))
        return failed(source + QStringLiteral(": format: ") +
                      Text::tr("expected \"crawlerlab-assignment-1\", got %1").arg(describe(root.value("format"))));
    Assignment a;
    a.file = source;
    a.name = root.value(QLatin1String("name")).toString(QFileInfo(source).completeBaseName());
    a.description = root.value(QLatin1String("description")).toString();
    if (!printableName(rd, a.name)) return failed(rd.error);
    if (!a.description.isValidUtf16())
        return failed(source + QStringLiteral(": description: ") +
                      Text::tr("the text holds a lone surrogate escape (such as \\ud800), which is no character"));
    double timeLimit = 10, memory = 1024;
    if (!rd.number(root, QStringLiteral("time_limit"), 0.1, 3600, &timeLimit) ||
        !rd.number(root, QStringLiteral("memory_limit_mb"), 64, 65536, &memory))
        return failed(rd.error);
    const QJsonValue tests = root.value(QLatin1String("tests"));
    if (!tests.isArray() || tests.toArray().isEmpty() || tests.toArray().size() > kMaxTests)
        return failed(source + QStringLiteral(": tests: ") +
                      Text::tr("expected a list of 1 to %1 tests, got %2").arg(kMaxTests).arg(describe(tests)));
    QSet<QString> names;
    const QJsonArray list = tests.toArray();
    for (int i = 0; i < list.size(); ++i) {
        rd.where = QStringLiteral("tests[%1]: ").arg(i);
        if (!list[i].isObject()) {
            rd.where.clear();
            rd.fail(QStringLiteral("tests[%1]").arg(i), Text::tr("expected an object, got ") + describe(list[i]));
            return failed(rd.error);
        }
        const QJsonObject o = list[i].toObject();
        const QJsonValue name = o.value(QLatin1String("name"));
        if (!name.isString() || name.toString().trimmed().isEmpty()) {
            rd.fail(QStringLiteral("name"), Text::tr("expected the test's name, got %1").arg(describe(name)));
            return failed(rd.error);
        }
        if (!printableName(rd, name.toString())) return failed(rd.error);
        rd.where = QStringLiteral("tests[%1] \"%2\": ").arg(i).arg(name.toString());
        if (QStringList{"submission", "points", "max_points", "percent"}.contains(name.toString())) {
            rd.fail(QStringLiteral("name"),
                    Text::tr("the summary CSV has a column of this name already; choose another"));
            return failed(rd.error);
        }
        if (names.contains(name.toString().normalized(QString::NormalizationForm_C))) {
            rd.fail(QStringLiteral("name"), Text::tr("another test has this name; each needs its own"));
            return failed(rd.error);
        }
        names.insert(name.toString().normalized(QString::NormalizationForm_C));  // the same name, written two ways
        GradingTest t;
        t.name = name.toString();
        t.timeLimit = timeLimit;
        t.memoryLimitMb = static_cast<int>(memory);
        if (!rd.test(o, &t)) return failed(rd.error);
        a.tests.push_back(std::move(t));
    }
    return a;
}

std::optional<Assignment> loadAssignment(const QString& path, QString* error) {
    QString reason;
    const std::optional<QByteArray> bytes = readInputFile(path, kMaxFileBytes, &reason);
    if (!bytes) {
        if (error) *error = path + QStringLiteral(": ") + reason;
        return std::nullopt;
    }
    return parseAssignment(*bytes, path, QFileInfo(path).absolutePath(), error);
}

}  // namespace crawlerlab::grading

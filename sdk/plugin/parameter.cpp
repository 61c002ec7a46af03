// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/plugin/parameter.h"

#include <QCoreApplication>
#include <QtNumeric>
#include <algorithm>

#include "sdk/number_text.h"

namespace crawlerlab {

namespace {

ParameterDescription describe(const QString& key, const QString& label, ParameterType type, const QVariant& value,
                              const QString& help) {
    ParameterDescription d;
    d.key = key;
    d.label = label;
    d.type = type;
    d.defaultValue = value;
    d.help = help;
    return d;
}

bool fail(QString* error, const QString& message);

}  // namespace

ParameterDescription& ParameterDescription::onlyWhen(const QString& key, const QStringList& values) {
    usedWhen[key] += values;
    return *this;
}

bool ParameterDescription::isUsedWith(const QVariantMap& values) const {
    for (auto it = usedWhen.begin(); it != usedWhen.end(); ++it)
        if (!it.value().contains(values.value(it.key()).toString())) return false;
    return true;
}

namespace {

bool fail(QString* error, const QString& message) {
    if (error) *error = message;
    return false;
}

// Text from the command line and typed values from the GUI both end up here; QVariant::toDouble() alone
// would accept "" or "abc" as 0, so the conversion is checked.
bool convert(const ParameterDescription& d, const QVariant& raw, QVariant* out, QString* error) {
    const QString where = QCoreApplication::translate("Parameter", "parameter '%1'").arg(d.key);
    const QString shown = raw.toString();
    bool ok = false;
    switch (d.type) {
    case ParameterType::Real: {
        // Typed text (a command line, `--set key=value`) is read as every number a user types is.
        double v = raw.toDouble(&ok);
        if (raw.typeId() == QMetaType::QString) ok = readDecimal(raw.toString(), &v);
        if (!ok || !qIsFinite(v))
            return fail(error, QCoreApplication::translate("Parameter", "%1: '%2' is not a number").arg(where, shown));
        if ((d.minimum.isValid() && v < d.minimum.toDouble()) || (d.maximum.isValid() && v > d.maximum.toDouble()))
            return fail(error, QCoreApplication::translate("Parameter", "%1: %2 is out of range [%3, %4]")
                                   .arg(where, shown, d.minimum.toString(), d.maximum.toString()));
        *out = v;
        return true;
    }
    case ParameterType::Integer: {
        qlonglong v = raw.toLongLong(&ok);
        if (raw.typeId() == QMetaType::QString) {
            long long typed = 0;
            ok = readWholeNumber(raw.toString(), &typed);
            v = typed;
        }
        if (!ok)
            return fail(error,
                        QCoreApplication::translate("Parameter", "%1: '%2' is not an integer").arg(where, shown));
        if ((d.minimum.isValid() && v < d.minimum.toLongLong()) || (d.maximum.isValid() && v > d.maximum.toLongLong()))
            return fail(error, QCoreApplication::translate("Parameter", "%1: %2 is out of range [%3, %4]")
                                   .arg(where, shown, d.minimum.toString(), d.maximum.toString()));
        *out = v;
        return true;
    }
    case ParameterType::Bool: {
        if (raw.typeId() == QMetaType::Bool) {
            *out = raw.toBool();
            return true;
        }
        const QString t = shown.trimmed().toLower();
        if (t == QLatin1String("true") || t == QLatin1String("1") || t == QLatin1String("yes"))
            *out = true;
        else if (t == QLatin1String("false") || t == QLatin1String("0") || t == QLatin1String("no"))
            *out = false;
        else
            return fail(error,
                        QCoreApplication::translate("Parameter", "%1: '%2' is not true or false").arg(where, shown));
        return true;
    }
    case ParameterType::Choice:
        if (!d.choices.contains(shown))
            return fail(error, QCoreApplication::translate("Parameter", "%1: '%2' is not one of %3")
                                   .arg(where, shown, d.choices.join(", ")));
        *out = shown;
        return true;
    case ParameterType::Text: *out = shown; return true;
    }
    return fail(error, QCoreApplication::translate("Parameter", "%1: unknown parameter type").arg(where));
}

}  // namespace

ParameterDescription ParameterDescription::real(const QString& key, const QString& label, double defaultValue,
                                                double minimum, double maximum, const QString& help) {
    ParameterDescription d = describe(key, label, ParameterType::Real, defaultValue, help);
    d.minimum = minimum;
    d.maximum = maximum;
    return d;
}

ParameterDescription ParameterDescription::integer(const QString& key, const QString& label, qlonglong defaultValue,
                                                   qlonglong minimum, qlonglong maximum, const QString& help) {
    ParameterDescription d = describe(key, label, ParameterType::Integer, defaultValue, help);
    d.minimum = minimum;
    d.maximum = maximum;
    return d;
}

ParameterDescription ParameterDescription::boolean(const QString& key, const QString& label, bool defaultValue,
                                                   const QString& help) {
    return describe(key, label, ParameterType::Bool, defaultValue, help);
}

ParameterDescription ParameterDescription::choice(const QString& key, const QString& label, const QStringList& choices,
                                                  const QString& defaultValue, const QString& help) {
    ParameterDescription d = describe(key, label, ParameterType::Choice, defaultValue, help);
    d.choices = choices;
    return d;
}

ParameterDescription ParameterDescription::text(const QString& key, const QString& label, const QString& defaultValue,
                                                const QString& help) {
    return describe(key, label, ParameterType::Text, defaultValue, help);
}

QString parameterTypeName(ParameterType type) {
    switch (type) {
    case ParameterType::Real: return QStringLiteral("real");
    case ParameterType::Integer: return QStringLiteral("integer");
    case ParameterType::Bool: return QStringLiteral("bool");
    case ParameterType::Choice: return QStringLiteral("choice");
    case ParameterType::Text: return QStringLiteral("text");
    }
    return QStringLiteral("unknown");
}

ParameterSet defaultParameters(const ParameterDescriptions& descriptions) {
    ParameterSet set;
    for (const ParameterDescription& d : descriptions) set.insert(d.key, d.defaultValue);
    return set;
}

std::optional<ParameterSet> resolveParameters(const ParameterDescriptions& descriptions, const ParameterSet& given,
                                              QString* error) {
    for (auto it = given.cbegin(); it != given.cend(); ++it) {
        const bool described = std::any_of(descriptions.cbegin(), descriptions.cend(),
                                           [&](const ParameterDescription& d) { return d.key == it.key(); });
        if (!described) {
            QStringList keys;
            for (const ParameterDescription& d : descriptions) keys << d.key;
            fail(error, QCoreApplication::translate("Parameter", "unknown parameter '%1' (known: %2)")
                            .arg(it.key(), keys.join(", ")));
            return std::nullopt;
        }
    }
    ParameterSet resolved;
    for (const ParameterDescription& d : descriptions) {
        QVariant value;
        if (!convert(d, given.value(d.key, d.defaultValue), &value, error)) return std::nullopt;
        resolved.insert(d.key, value);
    }
    return resolved;
}

QString namedByLabels(const QString& message, const ParameterDescriptions& descriptions) {
    QString named = message;
    for (const ParameterDescription& d : descriptions) {
        if (d.label.isEmpty()) continue;
        named.replace(QCoreApplication::translate("Parameter", "parameter '%1'").arg(d.key), d.label);
    }
    return named;
}

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "script_parameters.h"

#include <QCoreApplication>
#include <QStringList>

namespace crawlerlab::python {

namespace {
// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(PythonAgent)
};
}  // namespace

namespace py = pybind11;

namespace {

const QStringList kSpecKeys = {"default", "min", "max", "label", "help", "choices", "type"};

QString text(const py::handle& object) {
    return QString::fromStdString(py::str(object).cast<std::string>());
}

bool fail(QString* error, const QString& where, const QString& what) {
    if (error) *error = where + QStringLiteral(": ") + what;
    return false;
}

// Python's bool is an int: it is checked first everywhere.
bool isBool(const py::handle& v) {
    return py::isinstance<py::bool_>(v);
}
bool isInteger(const py::handle& v) {
    return !isBool(v) && py::isinstance<py::int_>(v);
}
bool isNumber(const py::handle& v) {
    return isInteger(v) || py::isinstance<py::float_>(v);
}

std::optional<ParameterType> typeFromName(const QString& name) {
    if (name == QLatin1String("real")) return ParameterType::Real;
    if (name == QLatin1String("integer")) return ParameterType::Integer;
    if (name == QLatin1String("bool")) return ParameterType::Bool;
    if (name == QLatin1String("choice")) return ParameterType::Choice;
    if (name == QLatin1String("text")) return ParameterType::Text;
    return std::nullopt;
}

bool describeOne(const QString& key, const py::handle& spec, ParameterDescription& d, QString* error) {
    const QString where = QStringLiteral("parameters['%1']").arg(key);
    py::dict fields;
    if (py::isinstance<py::dict>(spec)) {
        fields = py::reinterpret_borrow<py::dict>(spec);
        for (const auto& item : fields) {
            const QString field = text(item.first);
            if (!kSpecKeys.contains(field))
                return fail(error, where, Text::tr("unknown key '%1' (expected %2)").arg(field, kSpecKeys.join(", ")));
        }
        if (!fields.contains("default")) return fail(error, where, Text::tr("no 'default'"));
    } else {
        fields["default"] = spec;  // the shorthand: a default alone
    }
    const py::object value = fields["default"];
    std::optional<ParameterType> type;
    if (fields.contains("type")) {
        type = typeFromName(text(fields["type"]));
        if (!type)
            return fail(
                error, where,
                Text::tr("'type' is '%1' (expected real, integer, bool, choice or text)").arg(text(fields["type"])));
    } else if (isBool(value)) {
        type = ParameterType::Bool;
    } else if (isInteger(value)) {
        type = ParameterType::Integer;
    } else if (py::isinstance<py::float_>(value)) {
        type = ParameterType::Real;
    } else if (py::isinstance<py::str>(value)) {
        type = fields.contains("choices") ? ParameterType::Choice : ParameterType::Text;
    } else {
        return fail(error, where,
                    Text::tr("the default %1 is a %2; expected a bool, int, float or str")
                        .arg(text(py::repr(value)), text(value.get_type().attr("__name__"))));
    }
    d.key = key;
    d.type = *type;
    d.label = fields.contains("label") ? text(fields["label"]) : key;
    d.help = fields.contains("help") ? text(fields["help"]) : QString();
    switch (d.type) {
    case ParameterType::Real:
    case ParameterType::Integer: {
        const bool integer = d.type == ParameterType::Integer;
        if (integer ? !isInteger(value) : !isNumber(value))
            return fail(error, where,
                        Text::tr("the default %1 is not %2")
                            .arg(text(py::repr(value)), integer ? Text::tr("an integer") : Text::tr("a number")));
        d.defaultValue = integer ? QVariant(value.cast<qlonglong>()) : QVariant(value.cast<double>());
        for (const char* bound : {"min", "max"}) {
            if (!fields.contains(bound)) continue;
            const py::object b = fields[bound];
            if (integer ? !isInteger(b) : !isNumber(b))
                return fail(error, where,
                            Text::tr("'%1' is %2, not %3")
                                .arg(QLatin1String(bound), text(py::repr(b)),
                                     integer ? Text::tr("an integer") : Text::tr("a number")));
            (QLatin1String(bound) == QLatin1String("min") ? d.minimum : d.maximum) =
                integer ? QVariant(b.cast<qlonglong>()) : QVariant(b.cast<double>());
        }
        if (d.minimum.isValid() && d.maximum.isValid() && d.minimum.toDouble() > d.maximum.toDouble())
            return fail(error, where, Text::tr("'min' is greater than 'max'"));
        const double v = d.defaultValue.toDouble();
        if ((d.minimum.isValid() && v < d.minimum.toDouble()) || (d.maximum.isValid() && v > d.maximum.toDouble()))
            return fail(error, where, Text::tr("the default %1 is outside [min, max]").arg(text(py::repr(value))));
        return true;
    }
    case ParameterType::Bool:
        if (!isBool(value)) return fail(error, where, Text::tr("the default is not True or False"));
        d.defaultValue = value.cast<bool>();
        return true;
    case ParameterType::Choice: {
        if (!fields.contains("choices")) return fail(error, where, Text::tr("a choice needs 'choices'"));
        for (const py::handle& c : py::iter(fields["choices"])) {
            if (!py::isinstance<py::str>(c))
                return fail(error, where, Text::tr("'choices' must be strings, not %1").arg(text(py::repr(c))));
            d.choices << text(c);
        }
        d.defaultValue = text(value);
        if (!d.choices.contains(d.defaultValue.toString()))
            return fail(error, where,
                        Text::tr("the default '%1' is not one of the choices").arg(d.defaultValue.toString()));
        return true;
    }
    case ParameterType::Text:
        if (!py::isinstance<py::str>(value)) return fail(error, where, Text::tr("the default is not a str"));
        d.defaultValue = text(value);
        return true;
    }
    return fail(error, where, Text::tr("unknown type"));
}

}  // namespace

std::optional<ParameterDescriptions> describeScriptParameters(const py::handle& attribute, QString* error) {
    ParameterDescriptions descriptions;
    if (attribute.is_none()) return descriptions;
    if (!py::isinstance<py::dict>(attribute)) {
        fail(error, QStringLiteral("parameters"),
             Text::tr("expected a dict of name: description, got a %1")
                 .arg(text(attribute.get_type().attr("__name__"))));
        return std::nullopt;
    }
    try {
        for (const auto& item : py::reinterpret_borrow<py::dict>(attribute)) {
            if (!py::isinstance<py::str>(item.first) || !item.first.cast<std::string>().size() ||
                !py::str(item.first).attr("isidentifier")().cast<bool>()) {
                fail(error, QStringLiteral("parameters"),
                     Text::tr("the name %1 is not a Python identifier").arg(text(py::repr(item.first))));
                return std::nullopt;
            }
            ParameterDescription d;
            if (!describeOne(text(item.first), item.second, d, error)) return std::nullopt;
            descriptions << d;
        }
    } catch (const py::error_already_set& e) {
        fail(error, QStringLiteral("parameters"), QString::fromUtf8(e.what()));
        return std::nullopt;
    } catch (const py::cast_error& e) {
        // A number too large for a 64-bit integer or a double.
        fail(error, QStringLiteral("parameters"), QString::fromUtf8(e.what()));
        return std::nullopt;
    }
    return descriptions;
}

py::object pythonValue(const ParameterDescription& d, const QVariant& value) {
    switch (d.type) {
    case ParameterType::Real: return py::float_(value.toDouble());
    case ParameterType::Integer: return py::int_(value.toLongLong());
    case ParameterType::Bool: return py::bool_(value.toBool());
    case ParameterType::Choice:
    case ParameterType::Text: return py::str(value.toString().toStdString());
    }
    return py::none();
}

py::dict scriptKeywordArguments(const ParameterDescriptions& descriptions, const ParameterSet& values) {
    py::dict kwargs;
    for (const ParameterDescription& d : descriptions)
        kwargs[py::str(d.key.toStdString())] = pythonValue(d, values.value(d.key, d.defaultValue));
    return kwargs;
}

}  // namespace crawlerlab::python

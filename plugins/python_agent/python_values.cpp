// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "python_values.h"

#include <QCoreApplication>
#include <cmath>

namespace crawlerlab::python {

namespace {
// A class for lupdate to see the context of the Text::tr() calls below.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(PythonAgent)
};
}  // namespace

namespace {

bool fail(QString* why, const QString& message) {
    if (why) *why = message;
    return false;
}

// A number: int (not bool), float, or anything with __index__ or __float__ (NumPy scalars); not a str.
bool isNumber(PyObject* o) {
    return !PyBool_Check(o) && !PyUnicode_Check(o) &&
           (PyLong_Check(o) || PyFloat_Check(o) || PyIndex_Check(o) ||
            (Py_TYPE(o)->tp_as_number && Py_TYPE(o)->tp_as_number->nb_float));
}

bool collectNumbers(PyObject* o, int depth, std::vector<core::Value>& out, size_t limit, QString* why) {
    if (isNumber(o)) {
        const double v = PyFloat_AsDouble(o);
        if (v == -1.0 && PyErr_Occurred()) {
            PyErr_Clear();
            return fail(why, Text::tr("%1 is not a number").arg(shownValue(o)));
        }
        out.push_back(static_cast<core::Value>(v));
        return true;
    }
    if (depth == 0 || PyUnicode_Check(o) || PyBytes_Check(o))
        return fail(why, Text::tr("%1 is not a number").arg(shownValue(o)));
    PyObject* iterator = PyObject_GetIter(o);
    if (!iterator) {
        PyErr_Clear();
        return fail(why, Text::tr("%1 is neither a number nor a sequence of numbers").arg(shownValue(o)));
    }
    bool ok = true;
    while (PyObject* item = PyIter_Next(iterator)) {
        // Far more numbers than expected: stop reading (a generator may never end).
        ok = out.size() <= limit && collectNumbers(item, depth - 1, out, limit, why);
        Py_DECREF(item);
        if (!ok) break;
    }
    Py_DECREF(iterator);
    if (ok && PyErr_Occurred()) {
        PyErr_Clear();
        return fail(why, Text::tr("iterating over %1 raised an error").arg(shownValue(o)));
    }
    return ok;
}

std::optional<int> oneAction(PyObject* o) {
    if (PyBool_Check(o) || !PyIndex_Check(o)) return std::nullopt;
    const long a = PyLong_AsLong(o);
    if (a == -1 && PyErr_Occurred()) {
        PyErr_Clear();
        return std::nullopt;
    }
    if (a < 0 || a >= core::kActionCount) return std::nullopt;
    return static_cast<int>(a);
}

}  // namespace

QString shownValue(PyObject* object) {
    QString repr = QStringLiteral("?");
    if (PyObject* r = PyObject_Repr(object)) {
        if (const char* utf8 = PyUnicode_AsUTF8(r)) repr = QString::fromUtf8(utf8);
        Py_DECREF(r);
    }
    if (PyErr_Occurred()) PyErr_Clear();
    if (repr.size() > 60) repr = repr.left(57) + QStringLiteral("...");
    return QStringLiteral("%1 (%2)").arg(repr, QString::fromUtf8(Py_TYPE(object)->tp_name));
}

std::optional<int> actionFrom(PyObject* result, QString* why) {
    if (result == Py_None) return -1;
    if (!PyBool_Check(result) && PyIndex_Check(result)) {
        const long a = PyLong_AsLong(result);
        if (!(a == -1 && PyErr_Occurred()) && a >= -1 && a < core::kActionCount) return static_cast<int>(a);
        PyErr_Clear();
    }
    fail(why, Text::tr("returned %1; expected an action 0 (up), 1 (down), 2 (left) or 3 (right), or None "
                       "when the state has none")
                  .arg(shownValue(result)));
    return std::nullopt;
}

std::optional<std::vector<core::Value>> numbersFrom(PyObject* result, size_t count, int depth, QString* why) {
    std::vector<core::Value> numbers;
    numbers.reserve(count);
    QString inner;
    if (isNumber(result) || !collectNumbers(result, depth, numbers, count, &inner)) {
        fail(why, Text::tr("returned %1; expected %2 numbers%3")
                      .arg(shownValue(result))
                      .arg(count)
                      .arg(inner.isEmpty() ? QString() : QStringLiteral(" (") + inner + QStringLiteral(")")));
        return std::nullopt;
    }
    if (numbers.size() != count) {
        fail(why,
             Text::tr("returned %1 numbers; expected %2")
                 .arg(numbers.size() > count ? Text::tr("more than %1").arg(count) : QString::number(numbers.size()))
                 .arg(count));
        return std::nullopt;
    }
    return numbers;
}

std::optional<std::vector<core::ActionMask>> policyFrom(PyObject* result, size_t count, QString* why) {
    std::vector<core::ActionMask> masks;
    PyObject* entries = PySequence_Check(result) && !PyUnicode_Check(result)
                            ? PySequence_Fast(result, "policy() must return a sequence")
                            : nullptr;
    if (!entries) {
        PyErr_Clear();
        fail(why, Text::tr("returned %1; expected a list of %2 entries, one list of greedy actions per state")
                      .arg(shownValue(result))
                      .arg(count));
        return std::nullopt;
    }
    const Py_ssize_t n = PySequence_Fast_GET_SIZE(entries);
    bool ok = static_cast<size_t>(n) == count;
    if (!ok)
        fail(why, Text::tr("returned %1 entries; expected %2, one list of greedy actions per state").arg(n).arg(count));
    for (Py_ssize_t s = 0; ok && s < n; ++s) {
        PyObject* entry = PySequence_Fast_GET_ITEM(entries, s);
        core::ActionMask mask = 0;
        if (entry != Py_None) {
            if (const std::optional<int> single = oneAction(entry)) {
                mask = core::actionBit(*single);
            } else if (PyObject* iterator = PyObject_GetIter(entry)) {
                while (ok) {
                    PyObject* item = PyIter_Next(iterator);
                    if (!item) break;
                    const std::optional<int> a = oneAction(item);
                    if (a)
                        mask |= core::actionBit(*a);
                    else
                        ok = fail(
                            why,
                            Text::tr("entry %1 holds %2, which is not an action 0..3").arg(s).arg(shownValue(item)));
                    Py_DECREF(item);
                }
                Py_DECREF(iterator);
                if (PyErr_Occurred()) PyErr_Clear();
            } else {
                PyErr_Clear();
                ok = fail(why,
                          Text::tr("entry %1 is %2; expected a list of actions 0..3").arg(s).arg(shownValue(entry)));
            }
        }
        masks.push_back(mask);
    }
    Py_DECREF(entries);
    if (!ok) return std::nullopt;
    return masks;
}

std::optional<double> residualFrom(PyObject* result, QString* why) {
    if (result == Py_None) return 0.0;
    if (isNumber(result)) {
        const double v = PyFloat_AsDouble(result);
        if (!(v == -1.0 && PyErr_Occurred())) return std::fabs(v);
        PyErr_Clear();
    }
    fail(why, Text::tr("returned %1; expected None or a number (its TD error, charted as the residual)")
                  .arg(shownValue(result)));
    return std::nullopt;
}

}  // namespace crawlerlab::python

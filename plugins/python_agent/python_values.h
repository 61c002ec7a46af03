// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a Python agent's methods return, checked and turned into the SDK's types. A wrong type is the student's
// mistake to be told about, not a crash: every function says what it got and what was expected.
#include <QString>
#include <optional>
#include <vector>

#include "core/types.h"
#include "python_headers.h"

namespace crawlerlab::python {

/** A short, readable form of `object` for a message: its repr (cut at 60 characters) and its type. */
QString shownValue(PyObject* object);

/** act()'s result: an action 0..3 (an int or a NumPy integer), or -1 for None or -1. Nothing and `why`. */
std::optional<int> actionFrom(PyObject* result, QString* why);

/**
 * `count` numbers from a sequence (a list, a tuple, a NumPy array of any shape), nested to at most `depth`
 * levels. Nothing and `why` for another count, a non-number, or a string.
 */
std::optional<std::vector<core::Value>> numbersFrom(PyObject* result, size_t count, int depth, QString* why);

/**
 * policy()'s result: `count` entries, each a list (or tuple, set) of actions, one action, or None for none;
 * as action masks. Nothing and `why` otherwise.
 */
std::optional<std::vector<core::ActionMask>> policyFrom(PyObject* result, size_t count, QString* why);

/** learn()'s result: None (no residual to report) or a number, whose absolute value is the residual. */
std::optional<double> residualFrom(PyObject* result, QString* why);

}  // namespace crawlerlab::python

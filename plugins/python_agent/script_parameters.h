// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A Python agent's `parameters` class attribute, the description the GUI's editor and the CLI's --set are made
// from (docs/python.md):
//
//   parameters = {
//       "alpha": {"default": 0.5, "min": 0, "max": 1, "label": "Learning rate α", "help": "Step size"},
//       "episodes_per_decay": 100,                                  # a default alone: an unbounded integer
//       "variant": {"default": "q", "choices": ["q", "sarsa"]},
//   }
//
// The type follows the default (bool, int, float, str; str with choices is a choice) unless "type" says
// "real", "integer", "bool", "choice" or "text".
#include <QString>
#include <optional>

#include "python_headers.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab::python {

/**
 * The descriptions of `attribute` (the class attribute, or None when the class has none: no parameters).
 * Nothing and `error` ("parameters['alpha']: 'max' is not a number") when it is malformed. The GIL held.
 */
std::optional<ParameterDescriptions> describeScriptParameters(const pybind11::handle& attribute, QString* error);

/** The resolved values of `descriptions`' keys as Python keyword arguments (float, int, bool, str). */
pybind11::dict scriptKeywordArguments(const ParameterDescriptions& descriptions, const ParameterSet& values);

/** One resolved value as the Python object of its type. */
pybind11::object pythonValue(const ParameterDescription& description, const QVariant& value);

}  // namespace crawlerlab::python

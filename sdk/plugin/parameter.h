// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Parameter descriptions: what a plugin can be configured with. The GUI builds
// its settings forms and the CLI its options from them, so a plugin never
// parses text itself; it receives a ParameterSet already checked and typed.
#include <QList>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <QVariantMap>
#include <optional>

#include "sdk/sdk_export.h"

namespace crawlerlab {

enum class ParameterType { Real, Integer, Bool, Choice, Text };

/** One setting of a plugin. `minimum` and `maximum` are invalid QVariants when unbounded. */
struct CRAWLERLAB_SDK_EXPORT ParameterDescription {
    QString key;    ///< what the CLI option and the ParameterSet use, e.g. "gamma"
    QString label;  ///< what the GUI shows, e.g. "Discount γ"
    ParameterType type = ParameterType::Real;
    QVariant defaultValue;
    QVariant minimum;
    QVariant maximum;
    QStringList choices;  ///< the allowed values of a Choice
    QString help;
    /**
     * When the setting matters: for each key, the values of that (choice) parameter under which it is used;
     * every condition must hold. Empty: always. The GUI shows the setting only then (a softmax temperature
     * only for the softmax rule); it is accepted and stored either way.
     */
    QMap<QString, QStringList> usedWhen;

    /** Adds the condition "`key` is one of `values`" to usedWhen; returns *this for chaining. */
    ParameterDescription& onlyWhen(const QString& key, const QStringList& values);
    /** Whether every condition of usedWhen holds for `values` (a missing key counts as its default's absence). */
    bool isUsedWith(const QVariantMap& values) const;

    /** A real number in [minimum, maximum]. */
    static ParameterDescription real(const QString& key, const QString& label, double defaultValue, double minimum,
                                     double maximum, const QString& help);
    /** An integer in [minimum, maximum]. */
    static ParameterDescription integer(const QString& key, const QString& label, qlonglong defaultValue,
                                        qlonglong minimum, qlonglong maximum, const QString& help);
    static ParameterDescription boolean(const QString& key, const QString& label, bool defaultValue,
                                        const QString& help);
    /** One of `choices`; the default must be one of them. */
    static ParameterDescription choice(const QString& key, const QString& label, const QStringList& choices,
                                       const QString& defaultValue, const QString& help);
    static ParameterDescription text(const QString& key, const QString& label, const QString& defaultValue,
                                     const QString& help);
};

using ParameterDescriptions = QList<ParameterDescription>;

/** Parameter values by key. After resolveParameters() every described key is present with its type. */
using ParameterSet = QVariantMap;

/** "real", "integer", "bool", "choice", "text". */
CRAWLERLAB_SDK_EXPORT QString parameterTypeName(ParameterType type);

/** Every described key with its default value. */
CRAWLERLAB_SDK_EXPORT ParameterSet defaultParameters(const ParameterDescriptions& descriptions);

/**
 * Checks `given` against `descriptions` and completes it with the defaults.
 * Values may arrive as text (from the command line): "0.5", "true", "sarsa"
 * are converted to the described type. On failure returns nothing and sets
 * `error` to one line naming the key and what was expected, e.g.
 * "parameter 'gamma': 1.5 is out of range [0, 1]" or "unknown parameter 'gama'".
 */
CRAWLERLAB_SDK_EXPORT std::optional<ParameterSet> resolveParameters(const ParameterDescriptions& descriptions,
                                                                    const ParameterSet& given, QString* error);

/**
 * `message` with each "parameter 'key'" of `descriptions` (in the current language) replaced by the parameter's
 * label: the window shows "Diskontfaktor γ: …", the name beside the field, where the command line's messages keep
 * the key the user typed there.
 */
CRAWLERLAB_SDK_EXPORT QString namedByLabels(const QString& message, const ParameterDescriptions& descriptions);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The exploration rules of core/exploration.h as plugin parameters, part of the plugin API: the valueiteration
// and qlearning plugins offer them, and so may a student's agent (header-only, so each plugin module stays
// self-contained). The defaults are core's defaults: epsilon-greedy with a constant epsilon and random ties,
// so a plugin without these keys set behaves exactly as before they existed.
#include <QCoreApplication>

#include "core/exploration.h"
#include "sdk/plugin/parameter.h"

namespace crawlerlab {
namespace exploration_parameters {

/** The rules under which a plugin's own ε (its `epsilon`) is used: ε-greedy only (VDBE keeps an ε per state). */
inline QStringList epsilonRules() {
    return {QStringLiteral("epsilon-greedy")};
}

/**
 * `exploration`, `tie_break`, `temperature`, `counter_bonus`, `vdbe_sigma`, `range_bonus`, `range_optimism`,
 * `epsilon_decay`, `epsilon_min`; each but the rule itself is used only under the rules it belongs to
 * (ParameterDescription::usedWhen), so a form shows the softmax temperature for softmax only.
 */
inline ParameterDescriptions descriptions() {
    const QString rule = QStringLiteral("exploration");
    return {
        ParameterDescription::choice(
            QStringLiteral("exploration"), QCoreApplication::translate("ExplorationParameters", "Exploration rule"),
            {QStringLiteral("epsilon-greedy"), QStringLiteral("softmax"), QStringLiteral("counter"),
             QStringLiteral("vdbe"), QStringLiteral("scale-free-counter")},
            QStringLiteral("epsilon-greedy"),
            QCoreApplication::translate(
                "ExplorationParameters",
                "epsilon-greedy: a random action with probability ε; softmax: P(a) ∝ exp(q(a)/T); "
                "counter: argmax q(a) + c/√(1 + n(s,a)) (Thrun 1992); vdbe: ε-greedy with a per-state ε "
                "adapted from value differences (Tokic 2010); scale-free-counter: the counter rule in units u "
                "of the reward range seen so far, argmax q(a) + c·u/√(1 + n(s,a)), untried pairs believed "
                "to pay ρ·u (the robot's rule)")),
        ParameterDescription::choice(
            QStringLiteral("tie_break"), QCoreApplication::translate("ExplorationParameters", "Ties"),
            {QStringLiteral("random"), QStringLiteral("first"), QStringLiteral("repeat-last")},
            QStringLiteral("random"),
            QCoreApplication::translate("ExplorationParameters",
                                        "among tied greedy actions: random (seeded), first in the "
                                        "order up, down, left, right, as a microcontroller's "
                                        "`if (q > best)` loop keeps it, or repeat-last: the previous "
                                        "action if it is among them, else random"))
            .onlyWhen(rule, {QStringLiteral("epsilon-greedy"), QStringLiteral("counter"), QStringLiteral("vdbe"),
                             QStringLiteral("scale-free-counter")}),
        ParameterDescription::real(
            QStringLiteral("epsilon_decay"), QCoreApplication::translate("ExplorationParameters", "ε decay per step"),
            1, 0, 1,
            QCoreApplication::translate("ExplorationParameters", "ε(t) = max(ε_min, ε · decay^t); 1 keeps ε constant"))
            .onlyWhen(rule, epsilonRules()),
        ParameterDescription::real(QStringLiteral("epsilon_min"),
                                   QCoreApplication::translate("ExplorationParameters", "ε minimum"), 0, 0, 1,
                                   QCoreApplication::translate("ExplorationParameters", "the floor of a decaying ε"))
            .onlyWhen(rule, epsilonRules()),
        ParameterDescription::real(
            QStringLiteral("temperature"),
            QCoreApplication::translate("ExplorationParameters", "Softmax temperature T"), 1, 0, 1e6,
            QCoreApplication::translate("ExplorationParameters", "softmax: higher explores more; 0 is greedy"))
            .onlyWhen(rule, {QStringLiteral("softmax")}),
        ParameterDescription::real(
            QStringLiteral("counter_bonus"), QCoreApplication::translate("ExplorationParameters", "Counter bonus c"), 1,
            0, 1e6,
            QCoreApplication::translate("ExplorationParameters",
                                        "counter: weight of the bonus c/√(1 + n(s,a)) of rarely tried "
                                        "actions"))
            .onlyWhen(rule, {QStringLiteral("counter")}),
        ParameterDescription::real(
            QStringLiteral("range_bonus"), QCoreApplication::translate("ExplorationParameters", "Scale-free bonus c"),
            2, 0, 1e6,
            QCoreApplication::translate("ExplorationParameters",
                                        "scale-free-counter: the bonus c·u/√(1 + n(s,a)), u the range of "
                                        "the rewards seen so far"))
            .onlyWhen(rule, {QStringLiteral("scale-free-counter")}),
        ParameterDescription::real(
            QStringLiteral("range_optimism"),
            QCoreApplication::translate("ExplorationParameters", "Scale-free optimism ρ"), 0.1, 0, 1e6,
            QCoreApplication::translate("ExplorationParameters",
                                        "scale-free-counter: an untried pair is believed to pay ρ·u"))
            .onlyWhen(rule, {QStringLiteral("scale-free-counter")}),
        ParameterDescription::real(
            QStringLiteral("vdbe_sigma"), QCoreApplication::translate("ExplorationParameters", "VDBE σ"), 1, 0, 1e6,
            QCoreApplication::translate("ExplorationParameters",
                                        "vdbe: inverse sensitivity of ε(s) to the value change of a "
                                        "step"))
            .onlyWhen(rule, {QStringLiteral("vdbe")}),
    };
}

/**
 * Reads the keys of descriptions() from resolved parameters into `epsilon` and `exploration`; `epsilon`'s start
 * is the plugin's own `epsilon` and is left as it is. A decay of 1 keeps the schedule Constant, so the default
 * epsilon-greedy is bit for bit the old one.
 */
inline void apply(const ParameterSet& p, core::EpsilonSchedule& epsilon, core::ExplorationOptions& exploration) {
    const auto real = [&](const char* key) { return static_cast<core::Value>(p.value(QLatin1String(key)).toDouble()); };
    const core::Value decay = real("epsilon_decay");
    epsilon.kind = decay < 1 ? core::DecayKind::Exponential : core::DecayKind::Constant;
    epsilon.rate = decay;
    epsilon.end = real("epsilon_min");
    const QString rule = p.value(QStringLiteral("exploration")).toString();
    exploration.rule = rule == QLatin1String("softmax")              ? core::ExplorationRule::Softmax
                       : rule == QLatin1String("counter")            ? core::ExplorationRule::Counter
                       : rule == QLatin1String("vdbe")               ? core::ExplorationRule::Vdbe
                       : rule == QLatin1String("scale-free-counter") ? core::ExplorationRule::RangeCounter
                                                                     : core::ExplorationRule::EpsilonGreedy;
    const QString tie = p.value(QStringLiteral("tie_break")).toString();
    exploration.tieBreak = tie == QLatin1String("first")         ? core::TieBreak::FirstInOrder
                           : tie == QLatin1String("repeat-last") ? core::TieBreak::RepeatLast
                                                                 : core::TieBreak::Random;
    exploration.temperature.start = real("temperature");
    exploration.counterBonus = real("counter_bonus");
    exploration.vdbeSigma = real("vdbe_sigma");
    exploration.rangeBonus = real("range_bonus");
    exploration.rangeOptimism = real("range_optimism");
}

}  // namespace exploration_parameters
}  // namespace crawlerlab

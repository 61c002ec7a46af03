// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An experiment file (*.experiment.json, docs/experiments.md): one setup (environment and algorithm
// plugins with their parameters), run for a number of steps or episodes over N seeds, optionally
// sweeping one parameter over a list of values. Students write these by hand, so a bad file gives one
// line naming the key, like the world loader.
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QVariantList>
#include <cstdint>
#include <optional>
#include <vector>

#include "sdk/plugin/parameter.h"

namespace crawlerlab {

/** One environment of an "environment" sweep: a plugin with its parameters, shown as `label`. */
struct EnvironmentChoice {
    QString label;
    QString plugin;
    ParameterSet parameters;
};

struct ExperimentSpec {
    QString name;
    QString description;
    QString environment = QStringLiteral("gridworld");  ///< environment plugin id
    ParameterSet environmentParameters;
    QString algorithm = QStringLiteral("valueiteration");  ///< agent plugin id
    ParameterSet algorithmParameters;
    long long steps = 0;                 ///< steps per run; 0 when `episodes` is given
    long long episodes = 0;              ///< episodes per run (episodic worlds); 0 when `steps` is given
    long long episodeStepLimit = 10000;  ///< an episode is cut off after this many steps
    std::vector<uint32_t> seeds;
    /// The swept key: an algorithm parameter ("gamma", "epsilon", "alpha", ...), "algorithm" (plugin ids),
    /// "environment.KEY" (an environment parameter, e.g. "environment.table") or "environment" (whole
    /// environments, in sweepEnvironments). Empty when nothing is swept: then there is one value, labelled
    /// with the algorithm id.
    QString sweepKey;
    QVariantList sweepValues;                          ///< for "environment", the labels of sweepEnvironments
    std::vector<EnvironmentChoice> sweepEnvironments;  ///< only for an "environment" sweep
    /// What the results call each value when it is not the value's text (a world file's name without its
    /// folder and ".world.json"); empty, or one per value.
    QStringList sweepLabels;
    int window = 50;         ///< steps in the moving average of the reward
    int cycleInterval = 20;  ///< the greedy cycle is measured every this many steps
    QStringList metrics;     ///< what the summary reports (kKnownMetrics); all when the file names none

    /** How many (value, seed) runs the experiment has. */
    int runCount() const { return valueCount() * static_cast<int>(seeds.size()); }
    int valueCount() const { return sweepKey.isEmpty() ? 1 : static_cast<int>(sweepValues.size()); }
    /** What the charts and tables call value `index`, e.g. "0.95" or "qlearning". */
    QString valueLabel(int index) const;
    /** The algorithm id and its parameters for value `index` (the swept key set). */
    QString algorithmFor(int index) const;
    ParameterSet algorithmParametersFor(int index) const;
    /** The environment plugin id and its parameters for value `index`. */
    QString environmentFor(int index) const;
    ParameterSet environmentParametersFor(int index) const;
    /** Whether the sweep changes the environment ("environment" or "environment.KEY") rather than the agent. */
    bool sweepsEnvironment() const;
};

/** The summary metrics an experiment file may name in "metrics". */
extern const QStringList kKnownMetrics;

/**
 * Parses an experiment file's text. On failure returns nothing and sets `error` to one line naming the key,
 * e.g. "seeds: expected a positive integer or a list of integers, got \"ten\"". `source` prefixes the error.
 */
std::optional<ExperimentSpec> parseExperiment(const QByteArray& json, QString* error,
                                              const QString& source = QString());

/**
 * Reads and parses `path` ("-" for standard input, named "stdin"); the error starts with the file name. A relative
 * world file path (a text ending in
 * ".json") among the environment parameters or the swept environment values is read from the experiment
 * file's folder (the current folder for standard input) when the file is there, so an experiment and the reward tables
 * it uses travel together.
 */
std::optional<ExperimentSpec> loadExperiment(const QString& path, QString* error);

}  // namespace crawlerlab

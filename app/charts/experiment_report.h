// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Everything a report of an experiment needs, written into one folder by `crawlerlab-cli experiment --out` and
// by the GUI's Run ▸ Experiment ▸ Export alike, so both give the same files (docs/experiments.md).
#include <QSize>
#include <QString>

namespace crawlerlab {

struct ExperimentResults;
class PluginRegistry;

/**
 * Writes into `directory` (made if missing): steps.csv, episodes.csv (its header only when no episode ended),
 * cycles.csv, curves.csv, summary.csv, summary.json, the first seed's policy of every value under policies/
 * (JSON and CSV, its environment made through `registry`), and the charts learning-curve, gait-curve and
 * summary as PNG, SVG and PDF of `chartSize`. Stops at the first failure with `error` ("PATH: reason").
 */
bool writeExperimentReport(const ExperimentResults& results, const PluginRegistry& registry, const QString& directory,
                           const QSize& chartSize, QString* error);

}  // namespace crawlerlab

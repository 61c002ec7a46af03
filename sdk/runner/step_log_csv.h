// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The step log as CSV, for every program that writes one: the GUI's "Export the metrics", `crawlerlab-cli
// learn --csv` and an experiment's steps.csv and episodes.csv. One schema for step rows and one for episode
// rows (docs/step-log.md); an experiment puts its own columns (value, seed) in front of them.
#include <QByteArray>
#include <QString>
#include <QStringList>

#include "sdk/runner/metric_log.h"

namespace crawlerlab {

/** Which rows of a MetricLog a file holds. */
enum class LogRows {
    Steps,     ///< step,row,col,action,reward,cumulative_reward,moving_average,epsilon,residual
    Episodes,  ///< episode,end_step,length,return
};

/** A CSV file of step or episode rows of one run or of many, built in memory and saved atomically. */
class CRAWLERLAB_SDK_EXPORT StepLogCsv {
public:
    /** The header line; `leadingColumns` come before the schema's own (an experiment's value and seed). */
    explicit StepLogCsv(LogRows rows, const QStringList& leadingColumns = {});

    /**
     * Appends the rows `log` keeps, each starting with `leadingFields` (one per leading column). `cols` is the
     * width of the environment's grid, which turns a state into its row and column.
     */
    void add(const MetricLog& log, int cols, const QStringList& leadingFields = {});

    /** Appends `rows` (steps as MetricLog keeps them), for a CSV written while the run goes on. */
    void addSteps(const std::vector<StepMetrics>& rows, int cols);

    /** The text appended since the last call (the header at the first), which leaves the CSV empty. */
    QByteArray takeText();

    /** Writes the file atomically (sdk/atomic_save.h); false and `error` ("PATH: reason") when it cannot. */
    bool save(const QString& path, QString* error) const;

    const QByteArray& text() const { return text_; }

private:
    LogRows rows_;
    QByteArray text_;
};

/** `text` as one CSV field: as it is, or in quotes (with quotes doubled) when it holds `,`, `"`, CR or LF. */
CRAWLERLAB_SDK_EXPORT QString csvField(const QString& text);

/** The header (or a row) of `fields`, each through csvField(), without the line's end. */
CRAWLERLAB_SDK_EXPORT QString csvLine(const QStringList& fields);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// File → Export for the window: the value table and the learning curves as PNG, SVG or PDF, the run's
// metric log as CSV, and the learned policy with V and Q as JSON or CSV. Not a widget: each export returns
// whether it wrote, and tells what happened by signals (the window shows errors in its banner and the rest
// in its status bar).
#include <QObject>
#include <functional>

namespace crawlerlab::gui {

class LearningCurvesPanel;
class LearningSession;
class ValueTableView;

class Exports : public QObject {
    Q_OBJECT

public:
    /** Exports what `session` learns, as `valueTable` and `curves` show it. */
    Exports(LearningSession& session, ValueTableView& valueTable, LearningCurvesPanel& curves,
            QObject* parent = nullptr);

    /**
     * The value table as shown (V or Q view, a downloaded table's banner) as PNG, SVG or PDF (by suffix), cropped
     * to its content, under valueTableTitle(); the PNG at twice the screen's pixel ratio.
     */
    bool exportValueTable(const QString& path);
    /** The export's caption: the world, the algorithm, γ, ε and the step. */
    QString valueTableTitle() const;
    /**
     * How the window names the world that learns ("Flat surface (myrough.world.json)"), for the caption: the
     * same name as the title bar's. Unset: the model's own name.
     */
    void setWorldName(std::function<QString()> name) { worldName_ = std::move(name); }
    /** The learning curves, one file per chart: `base`-reward.png, ...; `suffix` png, svg or pdf. */
    bool exportCurves(const QString& base, const QString& suffix);
    /** The run's metric log, one row per step (and `path` with -episodes.csv for the episodes). */
    bool exportMetricsCsv(const QString& path);
    /** The learned policy with V and Q: JSON or CSV by suffix, with app/experiment's exporters. */
    bool exportPolicy(const QString& path);

signals:
    void errorOccurred(const QString& message);
    void statusMessage(const QString& message);

private:
    std::function<QString()> worldName_;
    bool report(bool ok, const QString& error, const QString& done);

    LearningSession& session_;
    ValueTableView& valueTable_;
    LearningCurvesPanel& curves_;
};

}  // namespace crawlerlab::gui

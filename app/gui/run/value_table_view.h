// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The value table (the paper's Figure 5): one cell per state with V(s) as a
// number and a colour, arrows for the greedy actions, the current state and
// the policy cycle from it (⊙) with its average reward; or, toggled, the
// learned Q(s,a) as four wedges per cell. Tables that are not the run's (the
// robot's downloaded R and V) carry a banner naming where and when they came
// from. It draws whatever snapshot it was last given and never talks to the
// runner, so painting can never stall learning. The same painting makes the
// exported picture, cropped to the table and its caption.
#include <QFontMetricsF>
#include <QWidget>

#include "sdk/planning.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

class DivergingColourMap;

class ValueTableView : public QWidget {
    Q_OBJECT

public:
    explicit ValueTableView(QWidget* parent = nullptr);

    /**
     * Shows `snapshot` of a run on `model` (null when the environment has no
     * model: then no walls, start, terminals or cycle are drawn, since they
     * would be guesses). `rows` x `cols` is the grid. Schedules a repaint.
     * Without a learned Q the Q view turns itself off.
     */
    void showSnapshot(const RunSnapshot& snapshot, const World* model, int rows, int cols);

    /** Tables from elsewhere (the robot's): `banner` says whence and when, over the table; empty: the run's. */
    void setSourceBanner(const QString& banner);
    QString sourceBanner() const { return banner_; }

    /** Q view (four wedges per cell) instead of the V view; only shown when the agent learns Q. */
    void setShowQ(bool showQ);
    bool showQ() const { return showQ_; }
    /** The snapshot has a learned Q(s,a) (Q-learning, SARSA), not one worked out from V. */
    bool hasQ() const;

    /** The greedy policy's cycle from the current state, computed with the model; not found without one. */
    const CycleReport& cycle() const { return cycle_; }
    bool hasCycle() const { return cycle_.cycle.found; }
    /** The line under the table, e.g. "Policy cycle ⊙: 10 steps, average reward 0.400 per step". */
    QString caption() const;
    /** What the legend under the caption explains: the V view's marks or the Q view's wedges. */
    QString legend() const;
    /** The legend as drawn at the view's width, in one or two lines. */
    QStringList legendLines() const;
    /** Every line of the legend fits the view's width (at worst at the smallest font): nothing is cut. */
    bool legendFits() const;

    /** Where cell (row, col) and its ⊙ are drawn; the tests read the rendered table there. */
    QRectF cellRect(int row, int col) const;
    QPointF cycleMarkCentre(int row, int col) const;

    /**
     * The table painted into `size` (from the top left) as in the window, with `title` (the world, the
     * algorithm, γ, ε, the step) over it; for the export, which gives contentSize() so nothing is blank.
     */
    void paintTable(QPainter& painter, const QSizeF& size, const QString& title = QString()) const;
    /** The width and height the table, its caption and `title` need with cells of `cellPixels`. */
    QSizeF contentSize(double cellPixels, const QString& title = QString()) const;
    /** An export's `title` ("world · algorithm · γ · ε · step") in `width`: the world's name is elided first. */
    static QString fittedTitle(const QString& title, const QFontMetricsF& metrics, double width);
    /** Whether a table was given to show (a run's or the robot's); an export of nothing is refused. */
    bool hasTable() const { return rows_ > 0 && cols_ > 0; }
    /** The side of a cell as shown now. */
    double shownCellSize() const { return cellSize(size(), false); }

    /** Times paintEvent ran: the responsiveness test counts frames with it. */
    long long paintCount() const { return paintCount_; }

    QSize sizeHint() const override { return {720, 600}; }
    QSize minimumSizeHint() const override { return {300, 280}; }

signals:
    void showQChanged(bool showQ);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double topMargin(bool titled) const;
    double cellSize(const QSizeF& area, bool titled) const;
    QRectF cellRectIn(const QSizeF& area, bool titled, int row, int col) const;
    QStringList wrapLegend(double width, QFont* font) const;
    void paintCells(QPainter& painter, const QSizeF& area, bool titled) const;
    /** The cells as one pixel each, scaled up: for cells too small to carry a number. */
    void paintCellColours(QPainter& painter, const QSizeF& area, bool titled, const DivergingColourMap& map) const;
    void paintAxes(QPainter& painter, const QSizeF& area, bool titled) const;
    void paintCaption(QPainter& painter, const QSizeF& area, bool titled) const;
    /** The legend under the caption at `top`, in `font` (not bold), wrapped to `width`. */
    void paintLegend(QPainter& painter, QFont font, double top, double width) const;
    void paintBanners(QPainter& painter, const QSizeF& area, const QString& title) const;
    bool consistent() const;

    RunSnapshot snapshot_;
    const World* model_ = nullptr;
    int rows_ = 0;
    int cols_ = 0;
    CycleReport cycle_;
    std::vector<bool> onCycle_;
    bool showQ_ = false;
    QString banner_;
    long long paintCount_ = 0;
};

}  // namespace crawlerlab::gui

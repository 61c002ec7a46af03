// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The value table (the paper's Figure 5): one cell per state with V(s) as a
// number and a colour, arrows for the greedy actions, the current state and
// the policy cycle from it (⊙) with its average reward; or, toggled, Q(s,a)
// as four wedges per cell. It draws whatever snapshot it was last given and
// never talks to the runner, so painting can never stall learning.
#include <QWidget>

#include "sdk/planning.h"
#include "sdk/runner/runner.h"

namespace crawlerlab::gui {

class ValueTableView : public QWidget {
    Q_OBJECT

public:
    explicit ValueTableView(QWidget* parent = nullptr);

    /**
     * Shows `snapshot` of a run on `model` (null when the environment has no
     * model: then no walls, start, terminals or cycle are drawn, since they
     * would be guesses). `rows` x `cols` is the grid. Schedules a repaint.
     */
    void showSnapshot(const RunSnapshot& snapshot, const World* model, int rows, int cols);

    /** Q view (four wedges per cell) instead of the V view; only shown when the snapshot has Q. */
    void setShowQ(bool showQ);
    bool showQ() const { return showQ_; }
    bool hasQ() const;

    /** The greedy policy's cycle from the current state, computed with the model; not found without one. */
    const CycleReport& cycle() const { return cycle_; }
    bool hasCycle() const { return cycle_.cycle.found; }
    /** The line under the table, e.g. "Policy cycle ⊙: 10 steps, average reward 0.400 per step". */
    QString caption() const;

    /** Where cell (row, col) and its ⊙ are drawn; the tests read the rendered table there. */
    QRectF cellRect(int row, int col) const;
    QPointF cycleMarkCentre(int row, int col) const;

    /** Times paintEvent ran: the responsiveness test counts frames with it. */
    long long paintCount() const { return paintCount_; }

    QSize sizeHint() const override { return {720, 600}; }
    QSize minimumSizeHint() const override { return {320, 280}; }

signals:
    void showQChanged(bool showQ);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double cellSize() const;
    void paintAxes(QPainter& painter) const;
    void paintCaption(QPainter& painter) const;
    bool consistent() const;

    RunSnapshot snapshot_;
    const World* model_ = nullptr;
    int rows_ = 0;
    int cols_ = 0;
    CycleReport cycle_;
    std::vector<bool> onCycle_;
    bool showQ_ = false;
    long long paintCount_ = 0;
};

}  // namespace crawlerlab::gui

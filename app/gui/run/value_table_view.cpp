// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/value_table_view.h"

#include <QFontMetricsF>
#include <QPainter>
#include <cmath>

#include "app/gui/painting/value_table_painting.h"

namespace crawlerlab::gui {

namespace {
// Room for the row and column numbers (the joint positions g_y and g_x) and for the caption.
const double kAxisMargin = 26;
const double kCaptionHeight = 64;

double largestMagnitude(const std::vector<core::Value>& values) {
    double largest = 0;
    for (core::Value v : values)
        if (std::isfinite(v)) largest = std::fmax(largest, std::fabs(v));
    return largest;
}
}  // namespace

ValueTableView::ValueTableView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // the whole widget is painted every frame
    setToolTip(
        tr("V(s) per state: blue positive, red negative. Arrows: the greedy actions (all ties); dashed "
           "and hollow: not tried yet. ⊙: the policy cycle from the current state (amber frame)."));
}

void ValueTableView::showSnapshot(const RunSnapshot& snapshot, const World* model, int rows, int cols) {
    snapshot_ = snapshot;
    model_ = model;
    rows_ = rows;
    cols_ = cols;
    cycle_ = CycleReport();
    onCycle_.assign(static_cast<size_t>(rows * cols), false);
    const size_t states = onCycle_.size();
    if (model_ && consistent() && snapshot_.agent.policy.size() == states && snapshot_.state >= 0 &&
        snapshot_.state < static_cast<core::StateId>(states)) {
        cycle_ = cycleOf(*model_, snapshot_.agent.policy.data(), snapshot_.state);
        for (core::StateId s : cycle_.states) onCycle_[s] = true;
    }
    update();
}

bool ValueTableView::consistent() const {
    const size_t states = static_cast<size_t>(rows_ * cols_);
    // A model of another size would be a world swapped between two frames: drawn as if there were none.
    return model_ && model_->rows == rows_ && model_->cols == cols_ && model_->cells.size() == states;
}

void ValueTableView::setShowQ(bool showQ) {
    if (showQ_ == showQ) return;
    showQ_ = showQ;
    emit showQChanged(showQ);
    update();
}

bool ValueTableView::hasQ() const {
    return snapshot_.agent.q.size() == static_cast<size_t>(rows_ * cols_ * core::kActionCount) && rows_ > 0;
}

QString ValueTableView::caption() const {
    if (rows_ == 0) return tr("No run yet");
    if (!model_) return tr("No model of this environment: the policy cycle cannot be computed");
    if (snapshot_.agent.policy.empty()) return tr("No policy yet");
    if (!cycle_.cycle.found) return tr("The greedy path from the current state ends: no policy cycle");
    return tr("Policy cycle ⊙: %n steps, average reward %1 per step", nullptr, cycle_.cycle.length)
        .arg(QString::number(cycle_.cycle.averageReward, 'f', 3));
}

double ValueTableView::cellSize() const {
    if (rows_ <= 0 || cols_ <= 0) return 0;
    const double width = (this->width() - kAxisMargin - 8) / cols_;
    const double height = (this->height() - kAxisMargin - kCaptionHeight - 4) / rows_;
    return std::floor(std::fmax(4.0, std::fmin(width, height)));
}

QRectF ValueTableView::cellRect(int row, int col) const {
    const double size = cellSize();
    const double left = kAxisMargin + std::floor((width() - kAxisMargin - 8 - size * cols_) / 2);
    return QRectF(left + col * size, kAxisMargin + row * size, size, size);
}

QPointF ValueTableView::cycleMarkCentre(int row, int col) const {
    return gui::cycleMarkCentre(cellRect(row, col));
}

void ValueTableView::paintEvent(QPaintEvent*) {
    ++paintCount_;
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    painter.setRenderHint(QPainter::Antialiasing);
    const size_t states = static_cast<size_t>(rows_ * cols_);
    const AgentSnapshot& agent = snapshot_.agent;
    const bool withModel = consistent();
    const bool qView = showQ_ && hasQ();
    const DivergingColourMap map(largestMagnitude(qView ? agent.q : agent.values));
    for (int row = 0; row < rows_; ++row) {
        for (int col = 0; col < cols_; ++col) {
            const core::StateId s = row * cols_ + col;
            const QRectF cell = cellRect(row, col);
            CellContent content;
            content.modelKnown = withModel;
            if (withModel) {
                content.kind = model_->cells[s];
                content.isStart = s == model_->start;
                content.available = core::availableActions(model_->view(), s);
            } else {
                content.available = 0xF;
            }
            if (content.kind == core::CellKind::Wall) {
                paintWallCell(painter, cell);
                continue;
            }
            content.hasValue = agent.values.size() == states;
            if (content.hasValue) content.value = agent.values[s];
            if (agent.policy.size() == states) content.greedy = agent.policy[s];
            content.visitedKnown = agent.visited.size() == states;
            if (content.visitedKnown) content.visited = agent.visited[s];
            content.hasQ = qView;
            for (int a = 0; qView && a < core::kActionCount; ++a) content.q[a] = agent.q[s * core::kActionCount + a];
            content.isCurrent = s == snapshot_.state;
            content.onCycle = onCycle_[s];
            if (qView) {
                paintQCell(painter, cell, content, map);
            } else {
                paintValueCell(painter, cell, content, map);
            }
            paintCellMarks(painter, cell, content);
        }
    }
    paintAxes(painter);
    paintCaption(painter);
}

void ValueTableView::paintAxes(QPainter& painter) const {
    QFont font = painter.font();
    font.setPixelSize(14);
    painter.setFont(font);
    painter.setPen(palette().color(QPalette::Text));
    for (int col = 0; col < cols_; ++col) {
        const QRectF cell = cellRect(0, col);
        painter.drawText(QRectF(cell.left(), 0, cell.width(), kAxisMargin), Qt::AlignCenter, QString::number(col));
    }
    for (int row = 0; row < rows_; ++row) {
        const QRectF cell = cellRect(row, 0);
        painter.drawText(QRectF(cell.left() - kAxisMargin, cell.top(), kAxisMargin - 4, cell.height()),
                         Qt::AlignRight | Qt::AlignVCenter, QString::number(row));
    }
}

void ValueTableView::paintCaption(QPainter& painter) const {
    const double top = rows_ > 0 ? cellRect(rows_ - 1, 0).bottom() + 6 : kAxisMargin;
    QFont font = painter.font();
    font.setBold(true);
    // The caption carries the cycle's average reward, the number students read off: shrink it to fit a
    // narrow view (docks beside it) rather than clip it.
    int pixels = 20;
    for (; pixels > 10; --pixels) {
        font.setPixelSize(pixels);
        if (QFontMetricsF(font).horizontalAdvance(caption()) <= width() - 16) break;
    }
    painter.setFont(font);
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(QRectF(8, top, width() - 16, 28), Qt::AlignHCenter | Qt::AlignVCenter, caption());
    font.setPixelSize(13);
    font.setBold(false);
    painter.setFont(font);
    const QString qLegend =
        tr("Q(s,a) per wedge · heavy outline: greedy · hatched: not tried yet · amber: current state");
    const QString vLegend =
        tr("V(s) · arrows: greedy actions (ties all shown) · dashed, hollow head: not tried yet"
           " · amber: current state");
    const QString legend = showQ_ && hasQ() ? qLegend : vLegend;
    for (pixels = 13; pixels > 9; --pixels) {
        font.setPixelSize(pixels);
        if (QFontMetricsF(font).horizontalAdvance(legend) <= width() - 16) break;
    }
    painter.setFont(font);
    const QString shown = QFontMetricsF(font).elidedText(legend, Qt::ElideRight, width() - 16);
    painter.drawText(QRectF(8, top + 28, width() - 16, 22), Qt::AlignHCenter | Qt::AlignVCenter, shown);
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/painting/world_grid_painting.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "app/gui/painting/value_table_painting.h"

namespace crawlerlab::gui {

namespace {
const QColor kSelection(255, 170, 0);  // the value table's amber "current" colour

QPolygonF triangle(const QRectF& cell, int action) {
    const QPointF c = cell.center();
    switch (action) {
    case core::Up: return QPolygonF({cell.topLeft(), cell.topRight(), c});
    case core::Down: return QPolygonF({cell.bottomLeft(), cell.bottomRight(), c});
    case core::Left: return QPolygonF({cell.topLeft(), cell.bottomLeft(), c});
    default: return QPolygonF({cell.topRight(), cell.bottomRight(), c});
    }
}

QColor kindColour(core::CellKind kind) {
    switch (kind) {
    case core::CellKind::Start: return QColor(200, 235, 200);
    case core::CellKind::Terminal: return QColor(255, 230, 150);
    case core::CellKind::Cliff: return QColor(240, 190, 190);
    default: return QColor(250, 250, 250);
    }
}

QString kindLetter(core::CellKind kind) {
    switch (kind) {
    case core::CellKind::Start: return QStringLiteral("S");
    case core::CellKind::Terminal: return QStringLiteral("T");
    case core::CellKind::Cliff: return QStringLiteral("C");
    default: return QString();
    }
}
}  // namespace

QRectF slotLabelRect(const QRectF& cell, int action) {
    const double w = cell.width() * 0.42, h = cell.height() * 0.2;
    QRectF box(0, 0, w, h);
    const QPointF c = cell.center();
    const double reach = cell.width() * 0.32;
    switch (action) {
    case core::Up: box.moveCenter(c + QPointF(0, -reach)); break;
    case core::Down: box.moveCenter(c + QPointF(0, reach)); break;
    case core::Left: box.moveCenter(c + QPointF(-reach * 0.92, 0)); break;
    default: box.moveCenter(c + QPointF(reach * 0.92, 0)); break;
    }
    return box;
}

DivergingColourMap rewardColourMap(const World& world) {
    double largest = 0;
    for (core::Value r : world.rewards)
        if (std::isfinite(r)) largest = std::fmax(largest, std::fabs(r));
    return DivergingColourMap(largest);
}

namespace {
// Rewards are typed by people, so they are shown as typed ("-1", "0.04", "10"), not padded to two
// decimals: four labels must fit in one cell side by side.
QString formatReward(double value) {
    if (!std::isfinite(value)) return QStringLiteral("∞");
    return QString::number(value, 'g', 3);
}

// A left or right label wider than its box would reach into the next cell's label.
const double kLabelOverflow = 1.0;
}  // namespace

int slotFontPixels(double cellWidth) {
    return static_cast<int>(std::fmax(9, std::fmin(18, cellWidth * 0.15)));
}

QString slotLabel(double value, const QFont& font, const QRectF& box) {
    const QString typed = formatReward(value);
    if (!std::isfinite(value)) return typed;
    // A computed table's rewards (the kinematic crawler's -21.93) in a small cell: fewer digits, still the value;
    // the first that fits, else the shortest. A large one reads as large ("123M", "1M"): "1.23e+08" did not fit
    // and was cut to ".2e+0", which a class reads as 0.2.
    QStringList candidates{typed, QString::number(value, 'g', 2)};
    if (std::fabs(value) >= 10 && std::fabs(value) < 1000)
        candidates.insert(1, QString::number(std::round(value) + 0.0, 'f', 0));
    if (std::fabs(value) >= 1000) {
        candidates = {shortNumber(value, 3), shortNumber(value, 2), shortNumber(value, 1)};
        if (std::fabs(value) < 1e5 && value == std::round(value)) candidates.prepend(QString::number(value, 'f', 0));
    }
    const QFontMetricsF metrics(font);
    for (const QString& candidate : candidates)
        if (metrics.horizontalAdvance(candidate) <= box.width() * kLabelOverflow) return candidate;
    return *std::min_element(candidates.begin(), candidates.end(),
                             [](const QString& a, const QString& b) { return a.size() < b.size(); });
}

void paintWorldCell(QPainter& painter, const QRectF& cell, const World& world, int row, int col,
                    const DivergingColourMap& map) {
    const core::StateId s = world.stateAt(row, col);
    const core::CellKind kind = world.cells[s];
    if (kind == core::CellKind::Wall) {
        paintWallCell(painter, cell);
        return;
    }
    const core::ActionMask available = core::availableActions(world.view(), s);
    QFont font = painter.font();
    font.setPixelSize(slotFontPixels(cell.width()));
    painter.setFont(font);
    for (int a = 0; a < core::kActionCount; ++a) {
        const double reward = world.reward(row, col, a);
        // An action the world does not allow (a blocked edge, a wall) is greyed: its reward is never paid.
        const bool allowed = core::hasAction(available, a);
        const QColor fill = allowed ? map.colourOf(reward) : QColor(215, 215, 215);
        painter.setPen(QPen(QColor(150, 150, 150), 1));
        painter.setBrush(fill);
        painter.drawPolygon(triangle(cell, a));
        painter.setPen(allowed ? DivergingColourMap::textColourOn(fill) : QColor(120, 120, 120));
        const QRectF box = slotLabelRect(cell, a);
        painter.drawText(box, Qt::AlignCenter, slotLabel(reward, font, box));
    }
    // The kind and the arrival reward in the middle, on the cell's kind colour.
    const double inner = cell.width() * 0.22;
    QRectF middle(0, 0, inner, inner);
    middle.moveCenter(cell.center());
    QString label = kindLetter(kind);
    if (!world.arrive.empty() && world.arrive[s] != 0) label += QStringLiteral("\n+") + formatReward(world.arrive[s]);
    if (kind != core::CellKind::Free || !label.isEmpty()) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(kindColour(kind));
        painter.drawEllipse(middle.adjusted(-4, -4, 4, 4));
        painter.setPen(Qt::black);
        painter.drawText(middle.adjusted(-8, -8, 8, 8), Qt::AlignCenter, label);
    }
    painter.setPen(QPen(QColor(90, 90, 90), 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(cell);
}

void paintSelection(QPainter& painter, const QRectF& cell, int action) {
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(kSelection, 4));
    painter.drawPolygon(triangle(cell.adjusted(3, 3, -3, -3), action));
    painter.setPen(QPen(kSelection, 2, Qt::DashLine));
    painter.drawRect(cell.adjusted(1, 1, -1, -1));
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/painting/value_table_painting.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QtMath>
#include <cmath>

namespace crawlerlab::gui {

namespace {
const QColor kGridLine(90, 90, 90);
const QColor kArrow(20, 20, 20);
const QColor kUntried(120, 120, 120);
const QColor kUnavailable(200, 200, 200);
const QColor kCurrent(255, 176, 0);

// Unit vectors of up, down, left, right in screen coordinates (row 0 at the top).
QPointF direction(int action) {
    switch (action) {
    case core::Up: return {0, -1};
    case core::Down: return {0, 1};
    case core::Left: return {-1, 0};
    default: return {1, 0};
    }
}

QFont fontOfHeight(const QPainter& painter, double pixels, bool bold) {
    QFont font = painter.font();
    font.setPixelSize(qMax(8, static_cast<int>(pixels)));
    font.setBold(bold);
    return font;
}

void drawArrow(QPainter& painter, const QPointF& from, int action, double length, bool tried) {
    const QPointF d = direction(action);
    const QPointF tip = from + d * length;
    const double head = length * 0.38;
    const QPointF side(-d.y(), d.x());
    QPen shaft(kArrow, qMax(2.0, length * 0.14), Qt::SolidLine, Qt::FlatCap);
    // An untried action: dashed shaft and hollow head. Both read on the white and on the dark end of the
    // colour map, where a grey arrow would vanish. Short dashes, so a short shaft still shows two of them.
    if (!tried) shaft.setDashPattern({1.1, 0.8});
    painter.setPen(shaft);
    painter.drawLine(from, tip - d * head * 0.8);
    const QPolygonF arrowHead({tip, tip - d * head + side * head * 0.55, tip - d * head - side * head * 0.55});
    painter.setPen(QPen(kArrow, qMax(1.5, length * 0.07), Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin));
    painter.setBrush(tried ? QBrush(kArrow) : QBrush(Qt::white));
    painter.drawPolygon(arrowHead);
    painter.setBrush(Qt::NoBrush);
}

// The triangle between the cell's centre and the edge an action leads to.
QPolygonF wedge(const QRectF& cell, int action) {
    const QPointF c = cell.center();
    switch (action) {
    case core::Up: return QPolygonF({c, cell.topLeft(), cell.topRight()});
    case core::Down: return QPolygonF({c, cell.bottomLeft(), cell.bottomRight()});
    case core::Left: return QPolygonF({c, cell.topLeft(), cell.bottomLeft()});
    default: return QPolygonF({c, cell.topRight(), cell.bottomRight()});
    }
}
}  // namespace

QString fitNumber(QPainter& painter, const QFont& font, double value, double width) {
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    QString text;
    for (int decimals = 2; decimals >= 0; --decimals) {
        text = formatValue(value, decimals);
        if (metrics.horizontalAdvance(text) <= width) return text;
    }
    // Still too wide without decimals (a large value in a small cell): a somewhat smaller font, as long as it
    // reads with its neighbours' (three quarters of theirs at the least)...
    const double magnitude = std::fabs(value);
    QFont smaller = font;
    const double scale = width / metrics.horizontalAdvance(text);
    const int least = magnitude >= 1000 ? qMax(6, (font.pixelSize() * 3 + 3) / 4) : 6;
    smaller.setPixelSize(qMax(least, static_cast<int>(std::floor(font.pixelSize() * scale))));
    painter.setFont(smaller);
    if (QFontMetricsF(smaller).horizontalAdvance(text) <= width) return text;
    // ...else thousands and millions as "12.3k" and "190M", rather than digits that run into the neighbour's.
    if (!std::isfinite(value) || magnitude < 1000) return text;
    painter.setFont(font);
    for (int significant = 3; significant >= 1; --significant) {
        text = shortNumber(value, significant);
        if (metrics.horizontalAdvance(text) <= width) return text;
    }
    painter.setFont(smaller);
    return text;
}

int axisLabelStep(double cellPixels) {
    // 1, 2, 5, 10, 20, 50, ...: numbers a reader counts in.
    const double least = kAxisLabelSpacing / std::fmax(cellPixels, 1e-6);
    for (int decade = 1;; decade *= 10)
        for (int factor : {1, 2, 5})
            if (factor * decade >= least || decade > 100000000) return factor * decade;
}

QColor wallColour() {
    return QColor(70, 70, 70);
}

QColor currentStateColour() {
    return kCurrent;
}

CellDetail cellDetail(double cellPixels) {
    const double size = qMax(0.0, cellPixels);
    CellDetail detail;
    // The fonts below 8 pixels are not drawn: fontOfHeight() would raise them to 8 in boxes made for less.
    detail.qNumbers = size * 0.13 >= 8;
    // V's number stays down to the cells the cliff and windy worlds get at 1024x768 (25-35 px; its font is raised
    // to 8 pixels there, with fewer decimals): V is what the lesson reads. Below 20 px it would be cut.
    detail.valueNumber = size >= 20;
    detail.minimumArrowLength = qMin(9.0, size * 0.32);
    detail.badgeSide = qMin(qMax(size * 0.17, 12.0), size * 0.4);
    detail.badgeFontPixels = qMax(8.0, detail.badgeSide * 0.78);
    return detail;
}

void paintWallCell(QPainter& painter, const QRectF& cell) {
    painter.fillRect(cell, wallColour());
    painter.fillRect(cell, QBrush(QColor(110, 110, 110), Qt::DiagCrossPattern));
    painter.setPen(QPen(kGridLine, 1));
    painter.drawRect(cell);
}

void paintValueCell(QPainter& painter, const QRectF& cell, const CellContent& content, const DivergingColourMap& map) {
    const QColor background = content.hasValue ? map.colourOf(content.value) : QColor(Qt::white);
    painter.fillRect(cell, background);
    painter.setPen(QPen(kGridLine, 1));
    painter.drawRect(cell);
    const double size = qMin(cell.width(), cell.height());
    // Below the corner marks (S and ⊙ end at 0.22 of the cell), so that they never cover a digit, and within the
    // cell with a margin, so that two neighbours' numbers never run together: fewer decimals, or a smaller font,
    // where the cell is small. The box is at least as high as the font, which a small cell's 8 pixels exceed.
    const QFont numberFont = fontOfHeight(painter, size * 0.21, true);
    const double margin = qMax(2.0, size * 0.05);
    const QRectF numberBox(cell.left() + margin, cell.top() + size * 0.22, cell.width() - 2 * margin,
                           qMax(size * 0.26, numberFont.pixelSize() * 1.25));
    const CellDetail detail = cellDetail(size);
    if (content.hasValue && detail.valueNumber) {
        painter.setPen(DivergingColourMap::textColourOn(background));
        const QString number = fitNumber(painter, numberFont, content.value, numberBox.width());
        painter.drawText(numberBox, Qt::AlignCenter, number);
    }
    // Arrows start from a common hub below the number, one per tied greedy action, in the room the number leaves;
    // a cell too small for a number has its arrows in the middle, never shrunk to dots.
    const double room = detail.valueNumber ? cell.bottom() - numberBox.bottom() : cell.height();
    const QPointF hub(cell.center().x(), detail.valueNumber ? numberBox.bottom() + room / 2 : cell.center().y());
    const double length =
        qMax(detail.minimumArrowLength,
             detail.valueNumber ? qMax(size * 0.15, qMin(size * 0.23, room / 2 - size * 0.04)) : size * 0.32);
    for (int a = 0; a < core::kActionCount; ++a) {
        if (!core::hasAction(content.greedy, a)) continue;
        const bool tried = !content.visitedKnown || core::hasAction(content.visited, a);
        drawArrow(painter, hub, a, length, tried);
    }
}

void paintQCell(QPainter& painter, const QRectF& cell, const CellContent& content, const DivergingColourMap& map) {
    const double size = qMin(cell.width(), cell.height());
    const QFont labelFont = fontOfHeight(painter, size * 0.13, false);
    const CellDetail detail = cellDetail(size);
    const bool showNumbers = detail.qNumbers;
    for (int a = 0; a < core::kActionCount; ++a) {
        const QPolygonF shape = wedge(cell, a);
        const bool available = core::hasAction(content.available, a);
        const bool tried = !content.visitedKnown || core::hasAction(content.visited, a);
        QColor fill = !available ? kUnavailable : tried ? map.colourOf(content.q[a]) : QColor(235, 235, 235);
        painter.setPen(QPen(kGridLine, 1));
        painter.setBrush(fill);
        painter.drawPolygon(shape);
        if (!available) continue;
        if (!tried) {
            // Untried pairs are hatched, so an initial 0 is never read as a learned 0.
            painter.setBrush(QBrush(kUntried, Qt::BDiagPattern));
            painter.drawPolygon(shape);
        }
        // Left and right labels sit nearer the centre in narrower boxes, so neighbouring cells' numbers never touch.
        if (!showNumbers) continue;
        const QPointF d = direction(a);
        const bool sideways = d.x() != 0;
        const double offset = sideways ? 0.28 : 0.33, boxWidth = sideways ? 0.4 : 0.5;
        const QPointF labelCentre = cell.center() + QPointF(d.x() * cell.width(), d.y() * cell.height()) * offset;
        const QRectF labelBox(labelCentre - QPointF(size * boxWidth / 2, size * 0.09),
                              QSizeF(size * boxWidth, size * 0.18));
        painter.setPen(tried ? DivergingColourMap::textColourOn(fill) : kUntried);
        // Within its box with a margin, so that the numbers of two neighbouring cells stay apart.
        painter.setFont(labelFont);
        const QString label =
            tried ? fitNumber(painter, labelFont, content.q[a], labelBox.width() * (sideways ? 0.65 : 0.9))
                  : QStringLiteral("–");
        painter.drawText(labelBox, Qt::AlignCenter, label);
    }
    painter.setBrush(Qt::NoBrush);
    // The greedy wedges get a heavy outline: the policy, read off the Q table.
    // (A small cell shows arrows instead: the outline and an arrow over it read as a blot.)
    painter.setPen(QPen(kArrow, qMax(2.0, size * 0.025)));
    for (int a = 0; a < core::kActionCount && showNumbers; ++a)
        if (core::hasAction(content.greedy, a)) painter.drawPolygon(wedge(cell, a));
    // Without its numbers a small cell shows the greedy actions as the V view does: the colours still tell the
    // values apart, the arrows the policy.
    if (!showNumbers) {
        for (int a = 0; a < core::kActionCount; ++a) {
            if (!core::hasAction(content.greedy, a)) continue;
            const bool tried = !content.visitedKnown || core::hasAction(content.visited, a);
            drawArrow(painter, cell.center(), a, qMax(detail.minimumArrowLength, size * 0.3), tried);
        }
    }
}

QPointF cycleMarkCentre(const QRectF& cell) {
    const double size = qMin(cell.width(), cell.height());
    const double radius = size * 0.085;
    return {cell.right() - size * 0.05 - radius, cell.top() + size * 0.05 + radius};
}

void paintCellMarks(QPainter& painter, const QRectF& cell, const CellContent& content) {
    const double size = qMin(cell.width(), cell.height());
    painter.setBrush(Qt::NoBrush);
    if (content.isCurrent) {
        // Black outside, amber inside: visible on the red and on the blue end of the colour map. Drawn first, so
        // that the marks inside it stay whole.
        const double width = qMax(3.0, size * 0.05);
        painter.setPen(QPen(Qt::black, width + 2, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
        painter.drawRect(cell.adjusted(width / 2, width / 2, -width / 2, -width / 2));
        painter.setPen(QPen(kCurrent, width, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
        painter.drawRect(cell.adjusted(width / 2, width / 2, -width / 2, -width / 2));
    }
    if (content.modelKnown) {
        const QString letter = content.kind == core::CellKind::Terminal ? QStringLiteral("T")
                               : content.kind == core::CellKind::Cliff  ? QStringLiteral("C")
                               : content.isStart                        ? QStringLiteral("S")
                                                                        : QString();
        if (!letter.isEmpty()) {
            // Never smaller than a letter can be read in: a small cell's badge keeps 12 pixels.
            const CellDetail detail = cellDetail(size);
            const QRectF badge(cell.left() + size * 0.03, cell.top() + size * 0.03, detail.badgeSide, detail.badgeSide);
            painter.setPen(Qt::NoPen);
            painter.setBrush(content.kind == core::CellKind::Cliff ? QColor(230, 97, 1) : QColor(40, 40, 40));
            painter.drawRoundedRect(badge, size * 0.03, size * 0.03);
            painter.setPen(Qt::white);
            painter.setFont(fontOfHeight(painter, detail.badgeFontPixels, true));
            painter.drawText(badge, Qt::AlignCenter, letter);
            painter.setBrush(Qt::NoBrush);
        }
        if (content.kind == core::CellKind::Terminal) {
            painter.setPen(QPen(QColor(40, 40, 40), qMax(1.0, size * 0.02)));
            painter.drawRect(cell.adjusted(size * 0.06, size * 0.06, -size * 0.06, -size * 0.06));
        }
    }
    if (content.onCycle) {
        // The paper's ⊙ (Figure 5): a ring with a dot, in the top-right corner.
        const double radius = size * 0.085;
        const QPointF centre = cycleMarkCentre(cell);
        painter.setPen(QPen(Qt::black, qMax(1.5, size * 0.022)));
        painter.setBrush(Qt::white);
        painter.drawEllipse(centre, radius, radius);
        painter.setBrush(Qt::black);
        painter.drawEllipse(centre, radius * 0.35, radius * 0.35);
        painter.setBrush(Qt::NoBrush);
    }
}

}  // namespace crawlerlab::gui

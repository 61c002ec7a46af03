// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Drawing one cell of the value table: what the cell shows (CellContent) and
// the painting of the V view (number, colour, greedy arrows), the Q view (four
// wedges) and the marks (start, terminal, current state, the policy cycle's ⊙).
// Sizes are fractions of the cell, so a 5x5 crawler and an 8x12 cliff are both
// legible on a projector.
#include <QRectF>

#include "app/gui/painting/diverging_colour_map.h"
#include "core/grid_world.h"
#include "sdk/short_number.h"

class QFont;
class QPainter;

namespace crawlerlab::gui {

struct CellContent {
    bool modelKnown = false;  ///< without a model the cell kind is unknown, so no wall, start or terminal is drawn
    core::CellKind kind = core::CellKind::Free;
    bool isStart = false;
    bool hasValue = false;
    double value = 0;
    core::ActionMask greedy = 0;     ///< the tied greedy actions
    core::ActionMask available = 0;  ///< from the model; every action when unknown
    bool visitedKnown = false;       ///< the agent reports which (s, a) it tried
    core::ActionMask visited = 0;
    bool hasQ = false;
    double q[core::kActionCount] = {0, 0, 0, 0};
    bool isCurrent = false;
    bool onCycle = false;
};

// formatValue() and shortNumber() (sdk/short_number.h): the numbers of the cells, as the charts write them.
/**
 * `value` as it fits `width` in `font`: with fewer decimals where two do not fit, and in a smaller font (set on
 * `painter`) where none still does not. `painter` is left with the font to draw it in.
 */
QString fitNumber(QPainter& painter, const QFont& font, double value, double width);

/** Row and column numbers stand at least this many pixels apart (numbers of up to four digits). */
const double kAxisLabelSpacing = 36;
/** Which row and column numbers a grid of `cellPixels` cells shows: every step-th (1, 2, 5, 10, 20, ...), from 0. */
int axisLabelStep(double cellPixels);
/** The colour of a wall cell, and the amber that marks the current state (also in the colour picture). */
QColor wallColour();
QColor currentStateColour();
/**
 * What a cell of `cellPixels` (its shorter side) shows: small cells drop detail rather than shrink it past
 * reading. The Q view's four numbers need an 8-pixel font in their wedges, else the cell shows its greedy
 * arrows; V's number needs as much; arrows and the S/C/T badge keep a size that reads as what it is.
 */
struct CellDetail {
    bool qNumbers = true;
    bool valueNumber = true;
    double minimumArrowLength = 0;  ///< pixels
    double badgeSide = 0;           ///< pixels
    double badgeFontPixels = 0;
};
CellDetail cellDetail(double cellPixels);
void paintWallCell(QPainter& painter, const QRectF& cell);
void paintValueCell(QPainter& painter, const QRectF& cell, const CellContent& content, const DivergingColourMap& map);
void paintQCell(QPainter& painter, const QRectF& cell, const CellContent& content, const DivergingColourMap& map);
/** The centre of the ⊙ a cycle state gets in `cell` (its top-right corner). */
QPointF cycleMarkCentre(const QRectF& cell);
/** Start and terminal letters, the current-state frame and the ⊙ of a cycle state, on top of either view. */
void paintCellMarks(QPainter& painter, const QRectF& cell, const CellContent& content);

}  // namespace crawlerlab::gui

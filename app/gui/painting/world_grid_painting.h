// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Drawing one cell of the reward editor: its kind as background and letter,
// the four reward triangles coloured like the value table (blue positive, red
// negative), each with its number, and the arrival reward in the middle.
#include <QRectF>

#include "app/gui/painting/diverging_colour_map.h"
#include "sdk/world.h"

class QFont;
class QPainter;

namespace crawlerlab::gui {

/** Where the number of `action`'s triangle is written in `cell`. */
QRectF slotLabelRect(const QRectF& cell, int action);

/** The colours of `world`'s rewards: the largest magnitude gets the strongest colour. */
DivergingColourMap rewardColourMap(const World& world);

/** The pixel size of the reward numbers in a cell `cellWidth` wide. */
int slotFontPixels(double cellWidth);

/**
 * `value` as its triangle shows it in `box` with `font`: as typed ("-1", "0.04", "21.9") where that fits,
 * else rounded to two significant digits or a whole number ("-22", "6.4"), so neighbours never overlap.
 */
QString slotLabel(double value, const QFont& font, const QRectF& box);

void paintWorldCell(QPainter& painter, const QRectF& cell, const World& world, int row, int col,
                    const DivergingColourMap& map);

/** The selected cell's frame and its selected triangle's outline. */
void paintSelection(QPainter& painter, const QRectF& cell, int action);

}  // namespace crawlerlab::gui

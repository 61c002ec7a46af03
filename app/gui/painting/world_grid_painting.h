// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Drawing one cell of the reward editor: its kind as background and letter,
// the four reward triangles coloured like the value table (blue positive, red
// negative), each with its number, and the arrival reward in the middle.
#include <QRectF>

#include "app/gui/painting/diverging_colour_map.h"
#include "sdk/world.h"

class QPainter;

namespace crawlerlab::gui {

/** Where the number of `action`'s triangle is written in `cell`. */
QRectF slotLabelRect(const QRectF& cell, int action);

/** The colours of `world`'s rewards: the largest magnitude gets the strongest colour. */
DivergingColourMap rewardColourMap(const World& world);

void paintWorldCell(QPainter& painter, const QRectF& cell, const World& world, int row, int col,
                    const DivergingColourMap& map);

/** The selected cell's frame and its selected triangle's outline. */
void paintSelection(QPainter& painter, const QRectF& cell, int action);

}  // namespace crawlerlab::gui

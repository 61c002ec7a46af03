// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A window of the program wholly on its screen, frame included: a dialog that opens taller than a projector, a
// floating dock restored wider than the screen in German or past its edge from a larger screen last time.
#include <QMargins>
#include <QRect>

class QWidget;

namespace crawlerlab::gui {

/** A title bar and borders as desktops draw them (GNOME's title bar is about 37 pixels, Openbox's 20). */
inline QMargins usualWindowFrame() {
    return QMargins(4, 36, 4, 4);
}

/**
 * Where a window whose frame is `frame` (title bar and borders included) goes to be inside `available`: moved
 * back when it sticks out, smaller when it is larger, never below `minimum` (its client size). `margins` is
 * what the frame adds to the client area.
 */
QRect frameInside(const QRect& frame, const QMargins& margins, const QRect& available, const QSize& minimum);

/** Moves and shrinks the top-level `window` (a dialog, a floating dock) onto the available part of its screen. */
void fitOnScreen(QWidget* window);

}  // namespace crawlerlab::gui

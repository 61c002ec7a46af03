// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/screen_fit.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>
#include <algorithm>

namespace crawlerlab::gui {

QRect frameInside(const QRect& frame, const QMargins& margins, const QRect& available, const QSize& minimum) {
    const QSize extra(margins.left() + margins.right(), margins.top() + margins.bottom());
    const QSize size = frame.size().boundedTo(available.size()).expandedTo(minimum + extra);
    // The title bar first: a window higher than the screen (a minimum that cannot shrink) keeps its top on it.
    const int x = std::max(available.left(), std::min(frame.left(), available.right() + 1 - size.width()));
    const int y = std::max(available.top(), std::min(frame.top(), available.bottom() + 1 - size.height()));
    return QRect(QPoint(x, y), size);
}

void fitOnScreen(QWidget* window) {
    const QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
    if (!screen || window->isMaximized() || window->isFullScreen()) return;
    // The window manager's frame once it has framed the window; a usual one until then.
    const QRect client = window->geometry(), framed = window->frameGeometry();
    QMargins margins(client.left() - framed.left(), client.top() - framed.top(), framed.right() - client.right(),
                     framed.bottom() - client.bottom());
    if (margins.isNull()) margins = usualWindowFrame();
    const QRect frame(client.topLeft() - QPoint(margins.left(), margins.top()), client.size().grownBy(margins));
    const QRect inside = frameInside(frame, margins, screen->availableGeometry(),
                                     window->minimumSizeHint().expandedTo(window->minimumSize()));
    if (inside == frame) return;
    // The client area, not move(): before the window manager has told the frame, move() put the client where
    // the frame should go, and the title bar above the screen.
    window->setGeometry(inside.marginsRemoved(margins));
}

}  // namespace crawlerlab::gui

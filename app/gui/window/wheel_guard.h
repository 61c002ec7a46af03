// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Keeps the mouse wheel from changing settings by accident. Qt gives a wheel turn to the spin box or combo box
// under the pointer, focused or not, so scrolling the setup panel or the robot link's panel past γ or the
// exploration rule changed them. The guard lets the wheel change such a box only while it has the keyboard focus
// (clicked or tabbed into); otherwise the turn scrolls the panel the box is in. Such boxes take the focus by the
// wheel too (Qt::WheelFocus, their default), and Qt gives it before any filter sees the turn: the guard makes
// every one of them Qt::StrongFocus (clicks and Tab) as it is polished, or the focus test would always pass.
#include <QObject>

namespace crawlerlab::gui {

class WheelGuard : public QObject {
    Q_OBJECT

public:
    /** Installs itself on the application; `parent` owns it. */
    explicit WheelGuard(QObject* parent);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QScrollBar>

namespace crawlerlab::gui {

WheelGuard::WheelGuard(QObject* parent) : QObject(parent) {
    qApp->installEventFilter(this);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::Wheel) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    // A spin box's wheel reaches its line edit first; the box is what has (or has not) the focus.
    QWidget* box = widget;
    while (box && !qobject_cast<QAbstractSpinBox*>(box) && !qobject_cast<QComboBox*>(box)) box = box->parentWidget();
    if (!box || box != widget || box->hasFocus()) return false;
    box->setFocusPolicy(Qt::StrongFocus);  // clicked or tabbed into, it takes the wheel again
    for (QWidget* up = box->parentWidget(); up; up = up->parentWidget())
        if (auto* area = qobject_cast<QAbstractScrollArea*>(up)) {
            QCoreApplication::sendEvent(area->verticalScrollBar(), event);
            break;
        }
    return true;
}

}  // namespace crawlerlab::gui

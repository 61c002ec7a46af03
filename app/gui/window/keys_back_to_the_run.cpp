// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/keys_back_to_the_run.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>

#include "app/gui/world/world_grid_editor.h"

namespace crawlerlab::gui {

namespace {
// A field typed into: a spin box, a line edit (on its own or in a spin box or combo box), the reward grid with a
// triangle selected (it takes letters as a field does). The reward grid's in-place field is not one of them:
// Escape there cancels the edit (WorldGridEditor), and a second Escape gives the keys back.
bool isField(QObject* object) {
    auto* widget = qobject_cast<QWidget*>(object);
    if (qobject_cast<WorldGridEditor*>(widget)) return true;
    if (!widget || !(qobject_cast<QAbstractSpinBox*>(widget) || qobject_cast<QLineEdit*>(widget))) return false;
    for (QWidget* up = widget->parentWidget(); up; up = up->parentWidget())
        if (qobject_cast<WorldGridEditor*>(up)) return false;
    return true;
}
}  // namespace

KeysBackToTheRun::KeysBackToTheRun(QWidget& window, QWidget& table) : QObject(&window), window_(window), table_(table) {
    table_.setFocusPolicy(Qt::ClickFocus);  // a click on the table takes the focus from a field
    qApp->installEventFilter(this);
}

void KeysBackToTheRun::giveBackAfter(QAction& action) {
    connect(&action, &QAction::triggered, this, [this] { giveBack(); });
}

void KeysBackToTheRun::giveBack() {
    QWidget* focused = QApplication::focusWidget();
    if (focused && window_.isAncestorOf(focused) && isField(focused)) table_.setFocus(Qt::OtherFocusReason);
}

bool KeysBackToTheRun::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress || static_cast<QKeyEvent*>(event)->key() != Qt::Key_Escape) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || !window_.isAncestorOf(widget) || !isField(widget) || !widget->hasFocus()) return false;
    table_.setFocus(Qt::ShortcutFocusReason);
    return true;
}

}  // namespace crawlerlab::gui

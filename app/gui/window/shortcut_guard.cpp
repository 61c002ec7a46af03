// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/window/shortcut_guard.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

#include "app/gui/world/world_grid_editor.h"

namespace crawlerlab::gui {

QList<QKeySequence> standardKeys(QKeySequence::StandardKey standard, const QKeySequence& usual) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(standard);
    if (!keys.contains(usual)) keys.prepend(usual);
    return keys;
}

bool takesText(const QWidget* widget) {
    if (!widget) return false;
    // The reward grid takes letters as a field does (WorldGridEditor::event): no "not available" for them.
    if (qobject_cast<const QLineEdit*>(widget) || qobject_cast<const QAbstractSpinBox*>(widget) ||
        qobject_cast<const WorldGridEditor*>(widget) || qobject_cast<const QTextEdit*>(widget) ||
        qobject_cast<const QPlainTextEdit*>(widget))
        return true;
    const auto* combo = qobject_cast<const QComboBox*>(widget);
    return combo && combo->isEditable();
}

ShortcutGuard::ShortcutGuard(QWidget& window, QList<QAction*> actions)
    : QObject(&window), window_(window), actions_(std::move(actions)) {
    qApp->installEventFilter(this);
}

bool ShortcutGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->window() != &window_ || takesText(widget)) return false;
    const auto* key = static_cast<QKeyEvent*>(event);
    const QKeySequence pressed(key->keyCombination());
    for (QAction* action : actions_) {
        if (action->isEnabled() || !action->shortcuts().contains(pressed)) continue;
        // Taken here: a chooser must never act on a run key.
        emit unavailable(action);
        return true;
    }
    return false;
}

}  // namespace crawlerlab::gui

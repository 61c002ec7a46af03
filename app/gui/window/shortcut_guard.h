// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Keeps the window's one-key shortcuts (N, Space, F, P, R, Q) from falling through to the focused widget. Qt
// passes the key of a disabled action on, so F pressed again at full speed would reach a focused World box and
// pick frozenlake-4x4 by its first letter. The guard watches key presses in the window: a key that belongs to a
// disabled action is taken and reported (unavailable(action)) instead, unless the focus is where text is typed
// (a spin box, a line edit), where the letter is meant for the text.
#include <QKeySequence>
#include <QList>
#include <QObject>

class QAction;
class QWidget;

namespace crawlerlab::gui {

class ShortcutGuard : public QObject {
    Q_OBJECT

public:
    /** Guards the shortcuts of `actions` in `window`; installs itself on the application. */
    ShortcutGuard(QWidget& window, QList<QAction*> actions);
    void addAction(QAction* action) { actions_.append(action); }

signals:
    /** The key of `action` was pressed while it was disabled; nothing else received it. */
    void unavailable(QAction* action);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget& window_;
    QList<QAction*> actions_;
};

/**
 * The platform's keys for `standard`, with `usual` added when they lack it: a desktop without its own key
 * bindings (a plain X11 window manager, as in a classroom's Openbox) has none for Save As or Full screen.
 */
QList<QKeySequence> standardKeys(QKeySequence::StandardKey standard, const QKeySequence& usual);

/** Whether `widget` takes typed text (line edits, spin boxes, editable combo boxes, text edits). */
bool takesText(const QWidget* widget);

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Gives the keyboard back to the run keys (Space, N, F, P, R, Ctrl+Z) once a parameter field is done with. A
// field that has the focus takes the letters typed, as it should, but nothing took the focus away again: a
// click on the value table or on a run button, or Escape, left the run keys dead with no word why. Now Escape
// in a field of the window, a click on the value table and a click on a run button move the focus to the
// value table (which leaves every key to the window's shortcuts); the field applies what it holds as it loses
// the focus.
#include <QObject>

class QAction;
class QWidget;

namespace crawlerlab::gui {

class KeysBackToTheRun : public QObject {
    Q_OBJECT

public:
    /** Watches the fields of `window`; the keyboard goes back to `table`. */
    KeysBackToTheRun(QWidget& window, QWidget& table);
    /** A click on `action`'s button (a run command) gives the keyboard back too. */
    void giveBackAfter(QAction& action);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void giveBack();

    QWidget& window_;
    QWidget& table_;
};

}  // namespace crawlerlab::gui

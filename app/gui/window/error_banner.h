// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// An error shown inside the window, above the value table. Unlike a message box it does not block: a run in a
// classroom keeps its window, and the tests can read the message without closing a dialog. The first line is the
// message; more lines (a Python agent's traceback) are shown below it as they are, in a fixed-width font.
#include <QFrame>

class QLabel;
class QScrollArea;

namespace crawlerlab::gui {

class ErrorBanner : public QFrame {
    Q_OBJECT

public:
    explicit ErrorBanner(QWidget* parent = nullptr);

    /** Shows `message` (e.g. the world loader's error, or a summary and a traceback) until dismissed or replaced. */
    void showError(const QString& message);
    void dismiss();

    /** The message shown, every line; empty when hidden. */
    QString message() const;
    /** The lines after the first (a traceback), as shown; empty when there are none. */
    QString details() const;

signals:
    /** The banner was shown (true) or hidden (false): the widget below gives up, or takes back, its lines. */
    void shownChanged(bool shown);

private:
    QLabel* text_;
    QLabel* details_;
    QScrollArea* scroll_ = nullptr;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A one-line error shown inside the window, above the value table. Unlike a
// message box it does not block: a run in a classroom keeps its window, and
// the tests can read the message without closing a dialog.
#include <QFrame>

class QLabel;

namespace crawlerlab::gui {

class ErrorBanner : public QFrame {
    Q_OBJECT

public:
    explicit ErrorBanner(QWidget* parent = nullptr);

    /** Shows `message` (one line, e.g. the world loader's error) until dismissed or replaced. */
    void showError(const QString& message);
    void dismiss();

    /** The message shown; empty when hidden. */
    QString message() const;

private:
    QLabel* text_;
};

}  // namespace crawlerlab::gui

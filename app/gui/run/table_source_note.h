// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The setup panel's note while the value table shows tables from elsewhere (the robot's downloaded R and V): the
// panel's environment and algorithm are then not what the table shows, and the note says so, names the source
// and offers the way back to the run's own tables. Hidden while the table is the run's.
#include <QFrame>

class QLabel;
class QPushButton;

namespace crawlerlab::gui {

class TableSourceNote : public QFrame {
    Q_OBJECT

public:
    explicit TableSourceNote(QWidget* parent = nullptr);

    /** Shown with `source` ("the robot at /dev/ttyUSB0, firmware 1.0, 10:42:07"); hidden when empty. */
    void setSource(const QString& source);
    QString text() const;
    QPushButton* backButton() const { return back_; }

signals:
    /** The user wants the run's tables back in the value table. */
    void backRequested();

private:
    QLabel* text_;
    QPushButton* back_;
};

}  // namespace crawlerlab::gui

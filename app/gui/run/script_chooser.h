// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The script of an algorithm that runs one (the python plugin's .py file): its name, "Choose…" for another
// and "Reload" for the same file after the student edited it.
#include <QWidget>

class QLineEdit;
class QPushButton;

namespace crawlerlab::gui {

class ScriptChooser : public QWidget {
    Q_OBJECT

public:
    explicit ScriptChooser(QWidget* parent = nullptr);

    /** Shows `file` as the one in use (empty: none yet); emits nothing. */
    void setFile(const QString& file);
    QString file() const { return file_; }

    /** Opens the file dialog, as the Choose… button does; emits fileChosen() unless it is cancelled. */
    void choose();

    /** The file dialog for a Python agent, starting beside `current`; empty when cancelled. */
    static QString askForFile(QWidget* parent, const QString& current);

    QPushButton* chooseButton() const { return choose_; }
    QPushButton* reloadButton() const { return reload_; }

signals:
    void fileChosen(const QString& file);
    void reloadRequested();

private:
    QString file_;
    QLineEdit* name_;
    QPushButton* choose_;
    QPushButton* reload_;
};

}  // namespace crawlerlab::gui

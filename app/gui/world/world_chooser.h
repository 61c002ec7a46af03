// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The grid world's "world" parameter as a teacher wants it: the presets by name,
// the world files opened in this session, and "Open world file…".
#include <QComboBox>

namespace crawlerlab::gui {

class WorldChooser : public QComboBox {
    Q_OBJECT

public:
    explicit WorldChooser(QWidget* parent = nullptr);

    /**
     * Shows `source` ("preset:NAME", a bare preset name, or a file path) as chosen, adding a file to the list;
     * emits nothing.
     */
    void setCurrentSource(const QString& source);
    /** Shows that the environment has no world to choose (the kinematic crawler, the robot); emits nothing. */
    void showNoWorld();
    QString currentSource() const { return current_; }
    /**
     * Marks the shown world as edited ("flat (edited)") or not: what learns is no longer the preset or file of
     * that name until it is saved.
     */
    void setEdited(bool edited);

signals:
    /** The user picked another world (a preset, a listed file, or one from the file dialog). */
    void worldRequested(const QString& source);

private:
    void onActivated(int index);
    int indexOfSource(const QString& source) const;
    void showItemUnedited();

    QString current_;
    int editedIndex_ = -1;  ///< the item whose text says "(edited)", -1 for none
    QString editedItemText_;
};

}  // namespace crawlerlab::gui

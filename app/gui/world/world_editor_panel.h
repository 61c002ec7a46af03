// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The reward and world editor's dock: the brushes (rewards, free, wall, start,
// terminal, cliff), the world's size, slip, edges and the selected cell's
// arrival reward, the presets, undo and redo, and the grid itself. Every
// change goes through the WorldDocument, so every change is undoable.
#include <QWidget>

class QActionGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace crawlerlab::gui {

class WorldDocument;
class WorldGridEditor;

class WorldEditorPanel : public QWidget {
    Q_OBJECT

public:
    explicit WorldEditorPanel(WorldDocument& document, QWidget* parent = nullptr);

    WorldGridEditor* grid() const { return grid_; }
    QSpinBox* rowsBox() const { return rows_; }
    QSpinBox* colsBox() const { return cols_; }
    QDoubleSpinBox* slipBox() const { return slip_; }
    QComboBox* presetBox() const { return presets_; }

    /** Disables editing with `reason` shown (an environment that cannot take an edited world). */
    void setEditable(bool editable, const QString& reason = QString());
    bool isEditable() const { return editable_; }

signals:
    /** A preset could not be loaded: the window shows why. */
    void errorOccurred(const QString& message);

private:
    QWidget* buildBrushes();
    QWidget* buildSettings();
    void showWorld();
    void showSelectedArrival();

    WorldDocument& document_;
    WorldGridEditor* grid_;
    QActionGroup* brushes_ = nullptr;
    QSpinBox* rows_ = nullptr;
    QSpinBox* cols_ = nullptr;
    QDoubleSpinBox* slip_ = nullptr;
    QComboBox* edges_ = nullptr;
    QDoubleSpinBox* arrival_ = nullptr;
    QComboBox* presets_ = nullptr;
    QLabel* note_ = nullptr;
    QWidget* controls_ = nullptr;
    bool updating_ = false;
    bool editable_ = true;
};

}  // namespace crawlerlab::gui

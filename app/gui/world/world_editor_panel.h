// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The reward and world editor's dock: the brushes (rewards, free, wall, start,
// terminal, cliff), the world's name, description, size, slip, edges and the
// selected cell's arrival reward, the presets, undo and redo, and the grid
// itself. Every change goes through the WorldDocument, so every change is
// undoable. The brushes sit in rows of three buttons, so the dock stays narrow
// without hiding any of them behind a tool bar's "»".
#include <QWidget>

class QActionGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QToolButton;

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
    QLineEdit* nameEdit() const { return name_; }
    QLineEdit* descriptionEdit() const { return description_; }
    /** Shows or folds away the world's settings (name, description, size, slip, edges, presets). */
    QToolButton* settingsToggle() const { return settingsToggle_; }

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
    QLineEdit* name_ = nullptr;
    QLineEdit* description_ = nullptr;
    QToolButton* settingsToggle_ = nullptr;
    QLabel* note_ = nullptr;
    QWidget* controls_ = nullptr;
    bool updating_ = false;
    bool editable_ = true;
};

}  // namespace crawlerlab::gui

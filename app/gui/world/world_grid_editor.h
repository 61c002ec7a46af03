// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// The reward editor's grid (the paper's Figure 6): every cell split into four
// triangles, one per action, each showing R(s,a). Click a triangle (or move
// there with the keyboard) and type a number to change it in place; with a
// cell brush chosen, a click paints the cell's kind instead.
#include <QWidget>
#include <optional>

#include "core/grid_world.h"

class QLineEdit;

namespace crawlerlab::gui {

class WorldDocument;

class WorldGridEditor : public QWidget {
    Q_OBJECT

public:
    explicit WorldGridEditor(WorldDocument& document, QWidget* parent = nullptr);

    /** No brush: clicks select a reward slot. A brush: clicks paint cells of that kind. */
    void setBrush(std::optional<core::CellKind> brush) { brush_ = brush; }
    std::optional<core::CellKind> brush() const { return brush_; }

    int selectedRow() const { return row_; }
    int selectedCol() const { return col_; }
    int selectedAction() const { return action_; }
    void select(int row, int col, int action);

    /** Opens the in-place editor on the selected slot, starting with `text` (all selected when empty). */
    void beginEdit(const QString& text = QString());
    bool isEditing() const;
    /** The in-place line edit (tests type into it). */
    QLineEdit* inPlaceEditor() const { return lineEdit_; }

    QRectF cellRect(int row, int col) const;
    /** The triangle of `action` in cell (row, col), as its bounding box's centre region. */
    QPointF slotCentre(int row, int col, int action) const;

    QSize sizeHint() const override { return {560, 560}; }
    QSize minimumSizeHint() const override { return {240, 240}; }

signals:
    void selectionChanged(int row, int col, int action);
    /** A typed reward was refused (beyond the float range): the world file loader's words, and where. */
    void refused(const QString& message);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    bool event(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    double cellSize() const;
    bool slotAt(const QPointF& point, int* row, int* col, int* action) const;
    void paintCell(QPainter& painter, int row, int col) const;
    void commitEdit();
    void cancelEdit();
    void placeEditor();

    WorldDocument& document_;
    std::optional<core::CellKind> brush_;
    int row_ = 0;
    int col_ = 0;
    int action_ = core::Up;
    QLineEdit* lineEdit_;
};

}  // namespace crawlerlab::gui

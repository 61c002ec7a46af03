// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A layout that puts its items side by side and starts a new row when the next one does not fit, like words
// in a paragraph: the run controls keep their whole labels in any language and at any window width. Its
// minimum height is that of the narrowest arrangement, one item per row, so a window at its minimum size never
// cuts a row off; wider, the rows fill up and the height left over goes to the value table.
#include <QLayout>
#include <QList>

namespace crawlerlab::gui {

class FlowLayout : public QLayout {
public:
    explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
    ~FlowLayout() override;

    void addItem(QLayoutItem* item) override;
    int count() const override { return static_cast<int>(items_.size()); }
    QLayoutItem* itemAt(int index) const override { return items_.value(index); }
    QLayoutItem* takeAt(int index) override;

    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return arrange(QRect(0, 0, width, 0), false); }
    QSize minimumSize() const override;
    QSize sizeHint() const override;
    void setGeometry(const QRect& rect) override;

private:
    /** Lays the items out in `rect` (when `apply`); returns the height used. */
    int arrange(const QRect& rect, bool apply) const;

    QList<QLayoutItem*> items_;
    int spacing_;
};

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/world/world_grid_editor.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>
#include <QRegularExpressionValidator>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/gui/painting/value_table_painting.h"
#include "app/gui/painting/world_grid_painting.h"
#include "app/gui/world/world_document.h"

namespace crawlerlab::gui {

namespace {
const double kMargin = 24;  // room for the row and column numbers
const int kEditorFontPixels = 16;
}  // namespace

WorldGridEditor::WorldGridEditor(WorldDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), lineEdit_(new QLineEdit(this)) {
    setFocusPolicy(Qt::StrongFocus);
    setToolTip(
        tr("R(s,a): click a cell's up, down, left or right triangle and type a number (Enter applies, Esc "
           "cancels). Arrow keys move between cells, Ctrl+arrow picks the triangle of that direction."));
    // "0.5" as in world files and "0,5" as German writes it: either mark is the decimal point (a C-locale
    // validator refused the comma, and "2,5" became 25); an exponent as in "1e-3" too.
    lineEdit_->setValidator(new QRegularExpressionValidator(
        QRegularExpression(QStringLiteral("[+-]?(\\d+([.,]\\d*)?|[.,]\\d+)([eE][+-]?\\d*)?")), lineEdit_));
    lineEdit_->setAlignment(Qt::AlignCenter);
    // The number being typed is read from the back of a classroom: larger than the triangles' labels.
    QFont font = lineEdit_->font();
    font.setPixelSize(kEditorFontPixels);
    lineEdit_->setFont(font);
    lineEdit_->hide();
    lineEdit_->installEventFilter(this);
    connect(&document_, &WorldDocument::edited, this, [this] { select(row_, col_, action_); });
    connect(&document_, &WorldDocument::loaded, this, [this] { select(row_, col_, action_); });
}

double WorldGridEditor::cellSize() const {
    const World& w = document_.world();
    if (w.rows <= 0 || w.cols <= 0) return 0;
    return std::floor(std::fmax(8.0, std::fmin((width() - kMargin - 4) / w.cols, (height() - kMargin - 4) / w.rows)));
}

QRectF WorldGridEditor::cellRect(int row, int col) const {
    const double size = cellSize();
    return QRectF(kMargin + col * size, kMargin + row * size, size, size);
}

QPointF WorldGridEditor::slotCentre(int row, int col, int action) const {
    return slotLabelRect(cellRect(row, col), action).center();
}

void WorldGridEditor::select(int row, int col, int action) {
    const World& w = document_.world();
    row_ = std::clamp(row, 0, std::max(0, w.rows - 1));
    col_ = std::clamp(col, 0, std::max(0, w.cols - 1));
    action_ = std::clamp(action, 0, core::kActionCount - 1);
    emit selectionChanged(row_, col_, action_);
    update();
}

bool WorldGridEditor::slotAt(const QPointF& point, int* row, int* col, int* action) const {
    const World& w = document_.world();
    const double size = cellSize();
    if (size <= 0) return false;
    const int c = static_cast<int>(std::floor((point.x() - kMargin) / size));
    const int r = static_cast<int>(std::floor((point.y() - kMargin) / size));
    if (r < 0 || r >= w.rows || c < 0 || c >= w.cols) return false;
    // The diagonals split the cell into four triangles: the nearest edge is the action's direction.
    const QRectF cell = cellRect(r, c);
    const double dx = (point.x() - cell.center().x()) / size, dy = (point.y() - cell.center().y()) / size;
    *row = r;
    *col = c;
    if (std::fabs(dy) >= std::fabs(dx))
        *action = dy < 0 ? core::Up : core::Down;
    else
        *action = dx < 0 ? core::Left : core::Right;
    return true;
}

void WorldGridEditor::paintEvent(QPaintEvent* event) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    painter.setRenderHint(QPainter::Antialiasing);
    const World& w = document_.world();
    const DivergingColourMap map = rewardColourMap(w);
    // Only the cells in sight: a large world reaches far beyond the widget, and a click repaints the whole of it.
    const double size = cellSize();
    if (size <= 0) return;  // no world (a robot in remote mode): nothing to draw, and no cell to divide by
    const QRectF exposed = QRectF(event->rect()).intersected(QRectF(rect()));
    const auto firstOf = [size](double from) { return std::max(0, static_cast<int>((from - kMargin) / size)); };
    const int lastRow = std::min(w.rows - 1, firstOf(exposed.bottom()));
    const int lastCol = std::min(w.cols - 1, firstOf(exposed.right()));
    for (int row = firstOf(exposed.top()); row <= lastRow; ++row)
        for (int col = firstOf(exposed.left()); col <= lastCol; ++col)
            paintWorldCell(painter, cellRect(row, col), w, row, col, map);
    if (w.rows > 0) {
        paintSelection(painter, cellRect(row_, col_), action_);
        QFont font = painter.font();
        font.setPixelSize(13);
        painter.setFont(font);
        painter.setPen(palette().color(QPalette::Text));
        const int step = axisLabelStep(size);
        const double box = std::fmax(size, kAxisLabelSpacing);
        for (int col = 0; col < w.cols; col += step)
            painter.drawText(QRectF(cellRect(0, col).center().x() - box / 2, 0, box, kMargin), Qt::AlignCenter,
                             QString::number(col));
        for (int row = 0; row < w.rows; row += step)
            painter.drawText(QRectF(0, cellRect(row, 0).center().y() - box / 2, kMargin - 4, box),
                             Qt::AlignRight | Qt::AlignVCenter, QString::number(row));
    }
}

void WorldGridEditor::mousePressEvent(QMouseEvent* event) {
    int row, col, action;
    if (!slotAt(event->position(), &row, &col, &action)) return;
    if (isEditing()) commitEdit();
    select(row, col, action);
    if (brush_) document_.setCellKind(row, col, *brush_);
    setFocus();
}

void WorldGridEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    mousePressEvent(event);
    if (!brush_) beginEdit();
}

void WorldGridEditor::keyPressEvent(QKeyEvent* event) {
    const bool slotKey = event->modifiers() & Qt::ControlModifier;
    int action = -1;
    switch (event->key()) {
    case Qt::Key_Up: action = core::Up; break;
    case Qt::Key_Down: action = core::Down; break;
    case Qt::Key_Left: action = core::Left; break;
    case Qt::Key_Right: action = core::Right; break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
    case Qt::Key_F2: beginEdit(); return;
    default: break;
    }
    if (action >= 0) {
        if (slotKey)
            select(row_, col_, action);
        else
            select(row_ + core::actionRowDelta(action), col_ + core::actionColDelta(action), action_);
        return;
    }
    const QString text = event->text();
    // A number typed on a selected slot starts editing it, as in a spreadsheet.
    if (text.size() == 1 && (text[0].isDigit() || text[0] == QLatin1Char('-') || text[0] == QLatin1Char('.'))) {
        beginEdit(text);
        return;
    }
    QWidget::keyPressEvent(event);
}

void WorldGridEditor::beginEdit(const QString& text) {
    const World& w = document_.world();
    if (w.rows <= 0) return;
    placeEditor();
    lineEdit_->setText(text.isEmpty() ? QString::number(w.reward(row_, col_, action_)) : text);
    if (text.isEmpty()) lineEdit_->selectAll();
    lineEdit_->show();
    lineEdit_->setFocus();
}

bool WorldGridEditor::isEditing() const {
    return lineEdit_->isVisible();
}

void WorldGridEditor::placeEditor() {
    // Over its triangle, but as large as a number being typed needs ("-12.75" and a few more digits), whatever the
    // cell's size; kept inside the grid.
    const QFontMetrics metrics(lineEdit_->font());
    const QSize size(std::max(metrics.horizontalAdvance(QStringLiteral("-0000.000")) + 16, 96), metrics.height() + 12);
    QRect box(QPoint(0, 0), size);
    box.moveCenter(slotLabelRect(cellRect(row_, col_), action_).center().toPoint());
    box.moveLeft(std::clamp(box.left(), 0, std::max(0, width() - box.width())));
    box.moveTop(std::clamp(box.top(), 0, std::max(0, height() - box.height())));
    lineEdit_->setGeometry(box);
}

void WorldGridEditor::commitEdit() {
    if (!isEditing()) return;
    bool ok = false;
    const QString typed = lineEdit_->text();
    const double value = QLocale::c().toDouble(QString(typed).replace(QLatin1Char(','), QLatin1Char('.')), &ok);
    // A reward is a float: 1e39 would be stored as infinity, which no world file may hold. Refused with the
    // loader's words, the field left open (on Enter) to correct it.
    if (ok && !(std::fabs(value) <= std::numeric_limits<float>::max())) {
        emit refused(
            QStringLiteral("rewards.%1[%2][%3]: ")
                .arg(QString::fromLatin1(core::actionName(action_)))
                .arg(row_)
                .arg(col_) +
            QCoreApplication::translate("WorldFile", "expected a finite number (at most 3.4e38 in size), got ") +
            typed);
        if (lineEdit_->hasFocus()) {
            lineEdit_->selectAll();
            return;
        }
        ok = false;
    }
    lineEdit_->hide();
    setFocus();
    if (ok) document_.setReward(row_, col_, action_, value);
}

bool WorldGridEditor::event(QEvent* event) {
    // A selected triangle takes what is typed as a field does (docs/user-guide.md): a letter or Space is the
    // editor's, never a run key ("nan" typed here pressed N, Next iteration). Escape gives the keys back (the
    // window's KeysBackToTheRun), Ctrl and Alt combinations stay the menus'.
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        const bool plain = !(key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier));
        if (plain && !key->text().isEmpty() && key->text()[0].isPrint()) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void WorldGridEditor::cancelEdit() {
    lineEdit_->hide();
    setFocus();
}

bool WorldGridEditor::eventFilter(QObject* watched, QEvent* event) {
    if (watched == lineEdit_ && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        // Taken here: QLineEdit passes Return on to its parent, where it would open the editor again.
        if (key == Qt::Key_Escape) {
            cancelEdit();
            return true;
        }
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            commitEdit();
            return true;
        }
    }
    if (watched == lineEdit_ && event->type() == QEvent::FocusOut && isEditing()) commitEdit();
    return QWidget::eventFilter(watched, event);
}

void WorldGridEditor::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    if (isEditing()) placeEditor();
}

}  // namespace crawlerlab::gui

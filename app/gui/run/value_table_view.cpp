// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/run/value_table_view.h"

#include <QFontMetricsF>
#include <QImage>
#include <QLocale>
#include <QPainter>
#include <cmath>

#include "app/gui/painting/value_table_painting.h"

namespace crawlerlab::gui {

namespace {
// Between an export title's parts, the world's name first (Exports::valueTableTitle).
const QString kTitleSeparator = QStringLiteral(" · ");
// Room for the row and column numbers (the joint positions g_y and g_x), for the caption and its legend of up to
// two lines, and for a banner line over the table (the source of downloaded tables, an export's title).
const double kAxisMargin = 26;
const double kCaptionLine = 28;
const double kLegendLine = 18;
const double kCaptionHeight = kCaptionLine + 2 * kLegendLine + 4;
const double kBannerLine = 26;
const QColor kBannerColour(255, 236, 179);

// Below this side a cell's number and arrows cannot be read: the table is drawn as the picture of its colours,
// one pixel a cell scaled up, so that a 400 x 400 world draws as quickly as a small one and is no grey mass.
const double kSmallestDetailedCell = 12;

double largestMagnitude(const std::vector<core::Value>& values) {
    double largest = 0;
    for (core::Value v : values)
        if (std::isfinite(v)) largest = std::fmax(largest, std::fabs(v));
    return largest;
}

// The largest pixel size from `largest` down to `smallest` at which `text` fits `width`.
int fittingPixels(QFont& font, const QString& text, double width, int largest, int smallest) {
    int pixels = largest;
    for (; pixels > smallest; --pixels) {
        font.setPixelSize(pixels);
        if (QFontMetricsF(font).horizontalAdvance(text) <= width) break;
    }
    font.setPixelSize(pixels);
    return pixels;
}
}  // namespace

ValueTableView::ValueTableView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // the whole widget is painted every frame
    setToolTip(
        tr("V(s) per state: blue positive, red negative. Arrows: the greedy actions (all ties); dashed "
           "and hollow: not tried yet. ⊙: the policy cycle from the current state (amber frame)."));
}

void ValueTableView::showSnapshot(const RunSnapshot& snapshot, const World* model, int rows, int cols) {
    snapshot_ = snapshot;
    model_ = model;
    rows_ = rows;
    cols_ = cols;
    cycle_ = CycleReport();
    onCycle_.assign(static_cast<size_t>(rows * cols), false);
    const size_t states = onCycle_.size();
    if (model_ && consistent() && snapshot_.agent.policy.size() == states && snapshot_.state >= 0 &&
        snapshot_.state < static_cast<core::StateId>(states)) {
        cycle_ = cycleOf(*model_, snapshot_.agent.policy.data(), snapshot_.state);
        for (core::StateId s : cycle_.states) onCycle_[s] = true;
    }
    // An agent that learns V (value iteration, the network) has no Q of its own: the Q view would show a table
    // it never learned, under a legend about trying pairs.
    if (showQ_ && !hasQ()) setShowQ(false);
    update();
}

void ValueTableView::setSourceBanner(const QString& banner) {
    if (banner_ == banner) return;
    banner_ = banner;
    update();
}

bool ValueTableView::consistent() const {
    const size_t states = static_cast<size_t>(rows_ * cols_);
    // A model of another size would be a world swapped between two frames: drawn as if there were none.
    return model_ && model_->rows == rows_ && model_->cols == cols_ && model_->cells.size() == states;
}

void ValueTableView::setShowQ(bool showQ) {
    if (showQ && !hasQ()) showQ = false;
    if (showQ_ == showQ) return;
    showQ_ = showQ;
    emit showQChanged(showQ);
    update();
}

bool ValueTableView::hasQ() const {
    return snapshot_.agent.learnsQ && rows_ > 0 &&
           snapshot_.agent.q.size() == static_cast<size_t>(rows_ * cols_ * core::kActionCount);
}

QString ValueTableView::caption() const {
    if (rows_ == 0) return tr("No run yet");
    if (!model_) return tr("No model of this environment: the policy cycle cannot be computed");
    if (snapshot_.agent.policy.empty()) return tr("No policy yet");
    if (!cycle_.cycle.found) return tr("The greedy path from the current state ends: no policy cycle");
    const QString average = QLocale().toString(cycle_.cycle.averageReward, 'f', 3);
    if (cycle_.cycle.length == 1) return tr("Policy cycle ⊙: 1 step, average reward %1 per step").arg(average);
    return tr("Policy cycle ⊙: %1 steps, average reward %2 per step").arg(cycle_.cycle.length).arg(average);
}

QString ValueTableView::legend() const {
    if (showQ_ && hasQ())
        return tr("Q(s,a) per wedge · heavy outline: greedy · hatched: not tried yet · amber: current state");
    return tr(
        "V(s) · arrows: greedy actions (ties all shown) · dashed, hollow head: not tried yet"
        " · amber: current state");
}

QStringList ValueTableView::wrapLegend(double width, QFont* font) const {
    const QString text = legend();
    if (fittingPixels(*font, text, width, 13, 11) > 11 || QFontMetricsF(*font).horizontalAdvance(text) <= width)
        return {text};
    // Two lines, broken where they come out most even: between two of the legend's parts, else between words.
    const auto evenest = [width](const QFontMetricsF& metrics, const QStringList& parts, const QString& separator,
                                 const QString& ending) {
        QStringList best;
        double widest = HUGE_VAL;
        for (int split = 1; split < parts.size(); ++split) {
            const QString first = parts.mid(0, split).join(separator) + ending;
            const QString second = parts.mid(split).join(separator);
            const double w = std::fmax(metrics.horizontalAdvance(first), metrics.horizontalAdvance(second));
            if (w <= width && w < widest) {
                widest = w;
                best = {first, second};
            }
        }
        return best;
    };
    const QString separator = QStringLiteral(" · ");
    for (int pixels = 13; pixels >= 9; --pixels) {
        font->setPixelSize(pixels);
        const QFontMetricsF metrics(*font);
        QStringList lines = evenest(metrics, text.split(separator), separator, QStringLiteral(" ·"));
        if (lines.isEmpty()) lines = evenest(metrics, text.split(QLatin1Char(' ')), QStringLiteral(" "), QString());
        if (!lines.isEmpty()) return lines;
    }
    return {text};
}

QStringList ValueTableView::legendLines() const {
    QFont font = this->font();
    return wrapLegend(width() - 16, &font);
}

bool ValueTableView::legendFits() const {
    QFont font = this->font();
    const double width = this->width() - 16;
    for (const QString& line : wrapLegend(width, &font))
        if (QFontMetricsF(font).horizontalAdvance(line) > width) return false;
    return true;
}

double ValueTableView::topMargin(bool titled) const {
    return kBannerLine * ((titled ? 1 : 0) + (banner_.isEmpty() ? 0 : 1));
}

double ValueTableView::cellSize(const QSizeF& area, bool titled) const {
    if (rows_ <= 0 || cols_ <= 0) return 0;
    const double width = (area.width() - kAxisMargin - 8) / cols_;
    const double height = (area.height() - topMargin(titled) - kAxisMargin - kCaptionHeight) / rows_;
    // Whole pixels, so that cells line up; a table with more cells than pixels is drawn as a picture that shrinks.
    const double side = std::fmin(width, height);
    return side >= 2 ? std::floor(side) : std::fmax(side, 0.01);
}

QRectF ValueTableView::cellRectIn(const QSizeF& area, bool titled, int row, int col) const {
    const double size = cellSize(area, titled);
    const double left = kAxisMargin + std::floor((area.width() - kAxisMargin - 8 - size * cols_) / 2);
    return QRectF(left + col * size, topMargin(titled) + kAxisMargin + row * size, size, size);
}

QRectF ValueTableView::cellRect(int row, int col) const {
    return cellRectIn(size(), false, row, col);
}

QPointF ValueTableView::cycleMarkCentre(int row, int col) const {
    return gui::cycleMarkCentre(cellRect(row, col));
}

QSizeF ValueTableView::contentSize(double cellPixels, const QString& title) const {
    const bool titled = !title.isEmpty();
    // At least as wide as the caption needs at a readable size.
    const double width = std::fmax(kAxisMargin + cols_ * cellPixels + 8, 420);
    return QSizeF(width, topMargin(titled) + kAxisMargin + rows_ * cellPixels + kCaptionHeight);
}

void ValueTableView::paintEvent(QPaintEvent*) {
    ++paintCount_;
    QPainter painter(this);
    paintTable(painter, size());
}

void ValueTableView::paintTable(QPainter& painter, const QSizeF& area, const QString& title) const {
    const bool titled = !title.isEmpty();
    painter.fillRect(QRectF(QPointF(0, 0), area), palette().color(QPalette::Base));
    painter.setRenderHint(QPainter::Antialiasing);
    paintCells(painter, area, titled);
    paintAxes(painter, area, titled);
    paintCaption(painter, area, titled);
    paintBanners(painter, area, title);
}

void ValueTableView::paintCells(QPainter& painter, const QSizeF& area, bool titled) const {
    const size_t states = static_cast<size_t>(rows_ * cols_);
    const AgentSnapshot& agent = snapshot_.agent;
    const bool withModel = consistent();
    const bool qView = showQ_ && hasQ();
    if (cellSize(area, titled) < kSmallestDetailedCell) {  // V's colours, also in the Q view: wedges would not show
        paintCellColours(painter, area, titled, DivergingColourMap(largestMagnitude(agent.values)));
        return;
    }
    const DivergingColourMap map(largestMagnitude(qView ? agent.q : agent.values));
    for (int row = 0; row < rows_; ++row) {
        for (int col = 0; col < cols_; ++col) {
            const core::StateId s = row * cols_ + col;
            const QRectF cell = cellRectIn(area, titled, row, col);
            CellContent content;
            content.modelKnown = withModel;
            if (withModel) {
                content.kind = model_->cells[s];
                content.isStart = s == model_->start;
                content.available = core::availableActions(model_->view(), s);
            } else {
                content.available = 0xF;
            }
            if (content.kind == core::CellKind::Wall) {
                paintWallCell(painter, cell);
                continue;
            }
            content.hasValue = agent.values.size() == states;
            if (content.hasValue) content.value = agent.values[s];
            if (agent.policy.size() == states) content.greedy = agent.policy[s];
            content.visitedKnown = agent.visited.size() == states;
            if (content.visitedKnown) content.visited = agent.visited[s];
            content.hasQ = qView;
            for (int a = 0; qView && a < core::kActionCount; ++a) content.q[a] = agent.q[s * core::kActionCount + a];
            content.isCurrent = s == snapshot_.state;
            content.onCycle = onCycle_[s];
            if (qView) {
                paintQCell(painter, cell, content, map);
            } else {
                paintValueCell(painter, cell, content, map);
            }
            paintCellMarks(painter, cell, content);
        }
    }
}

void ValueTableView::paintCellColours(QPainter& painter, const QSizeF& area, bool titled,
                                      const DivergingColourMap& map) const {
    const size_t states = static_cast<size_t>(rows_ * cols_);
    const std::vector<core::Value>& values = snapshot_.agent.values;
    const bool withModel = consistent();
    QImage picture(cols_, rows_, QImage::Format_RGB32);
    for (int row = 0; row < rows_; ++row) {
        auto* line = reinterpret_cast<QRgb*>(picture.scanLine(row));
        for (int col = 0; col < cols_; ++col) {
            const core::StateId s = row * cols_ + col;
            if (withModel && model_->cells[s] == core::CellKind::Wall)
                line[col] = wallColour().rgb();
            else
                line[col] = values.size() == states ? map.colourOf(values[s]).rgb() : qRgb(255, 255, 255);
        }
    }
    const QRectF first = cellRectIn(area, titled, 0, 0);
    painter.save();
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(QRectF(first.topLeft(), QSizeF(first.width() * cols_, first.height() * rows_)), picture);
    // The current state stays in sight however small its cell: an amber square of five pixels at least.
    if (snapshot_.state >= 0 && static_cast<size_t>(snapshot_.state) < states) {
        const QRectF cell = cellRectIn(area, titled, snapshot_.state / cols_, snapshot_.state % cols_);
        const double side = std::fmax(cell.width(), 5.0);
        painter.fillRect(QRectF(cell.center().x() - side / 2, cell.center().y() - side / 2, side, side),
                         currentStateColour());
    }
    painter.restore();
}

void ValueTableView::paintAxes(QPainter& painter, const QSizeF& area, bool titled) const {
    QFont font = this->font();
    font.setPixelSize(rows_ > 100 ? 10 : 14);  // three-digit row numbers fit the margin
    painter.setFont(font);
    painter.setPen(palette().color(QPalette::Text));
    const double top = topMargin(titled);
    // Every step-th number where cells are narrower than a number; each in a box as wide as the numbers' spacing.
    const int step = axisLabelStep(cellSize(area, titled));
    for (int col = 0; col < cols_; col += step) {
        const QRectF cell = cellRectIn(area, titled, 0, col);
        const double width = std::fmax(cell.width(), kAxisLabelSpacing);
        painter.drawText(QRectF(cell.center().x() - width / 2, top, width, kAxisMargin), Qt::AlignCenter,
                         QString::number(col));
    }
    for (int row = 0; row < rows_; row += step) {
        const QRectF cell = cellRectIn(area, titled, row, 0);
        const double height = std::fmax(cell.height(), kAxisLabelSpacing);
        painter.drawText(QRectF(cell.left() - kAxisMargin, cell.center().y() - height / 2, kAxisMargin - 4, height),
                         Qt::AlignRight | Qt::AlignVCenter, QString::number(row));
    }
}

void ValueTableView::paintCaption(QPainter& painter, const QSizeF& area, bool titled) const {
    const double top =
        rows_ > 0 ? cellRectIn(area, titled, rows_ - 1, 0).bottom() + 4 : topMargin(titled) + kAxisMargin;
    const double width = area.width() - 16;
    QFont font = this->font();
    font.setBold(true);
    // The caption carries the cycle's average reward, the number students read off: shrink it to fit a
    // narrow view (docks beside it) rather than clip it: at 1024x768 with the editor dock the view is about
    // 300 pixels wide, where a 14-step cycle's caption needs 9-pixel letters.
    fittingPixels(font, caption(), width, 20, 8);
    painter.setPen(palette().color(QPalette::Text));
    const QRectF line(8, top, width, kCaptionLine);
    if (QFontMetricsF(font).horizontalAdvance(caption()) > width) {
        // Too long for one line even at the smallest size (German, a narrow view): two lines of 11-pixel letters
        // fit the caption's height, so the average reward is read in full.
        font.setPixelSize(11);
        const QRectF wrapped = QFontMetricsF(font).boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, caption());
        if (wrapped.height() <= kCaptionLine + 1) {
            painter.setFont(font);
            painter.drawText(line, Qt::AlignHCenter | Qt::AlignVCenter | Qt::TextWordWrap, caption());
            font.setBold(false);
            paintLegend(painter, font, top, width);
            return;
        }
        fittingPixels(font, caption(), width, 20, 8);
    }
    painter.setFont(font);
    // Still too long at the smallest size (a long reason in a narrow view): its end gives way, never both ends.
    const QString text = QFontMetricsF(font).elidedText(caption(), Qt::ElideRight, width);
    painter.drawText(line, Qt::AlignHCenter | Qt::AlignVCenter, text);
    font.setBold(false);
    paintLegend(painter, font, top, width);
}

void ValueTableView::paintLegend(QPainter& painter, QFont font, double top, double width) const {
    const QStringList lines = wrapLegend(width, &font);
    painter.setFont(font);
    for (int i = 0; i < lines.size(); ++i)
        painter.drawText(QRectF(8, top + kCaptionLine + i * kLegendLine, width, kLegendLine),
                         Qt::AlignHCenter | Qt::AlignVCenter, lines[i]);
}

QString ValueTableView::fittedTitle(const QString& title, const QFontMetricsF& metrics, double width) {
    const QString shown = metrics.elidedText(title, Qt::ElideMiddle, width);
    // Too long even so: the world's name gives way, the algorithm and the numbers that say what was learned
    // never do (the middle's "…" had made Q-learning's title read as SARSA's).
    const qsizetype nameEnd = title.indexOf(kTitleSeparator);
    if (shown == title || nameEnd <= 0) return shown;
    const QString rest = title.mid(nameEnd);
    const double room = width - metrics.horizontalAdvance(rest);
    if (room < metrics.horizontalAdvance(QStringLiteral("W…"))) return metrics.elidedText(title, Qt::ElideRight, width);
    return metrics.elidedText(title.left(nameEnd), Qt::ElideRight, room) + rest;
}

void ValueTableView::paintBanners(QPainter& painter, const QSizeF& area, const QString& title) const {
    double top = 0;
    const auto line = [&](const QString& text, const QColor& background, bool bold, bool isTitle) {
        const QRectF strip(0, top, area.width(), kBannerLine - 2);
        painter.fillRect(strip, background);
        QFont font = this->font();
        font.setBold(bold);
        const double width = area.width() - 12;
        fittingPixels(font, text, width, 14, 9);
        painter.setFont(font);
        painter.setPen(QColor(40, 40, 40));
        const QFontMetricsF metrics(font);
        const QString shown =
            isTitle ? fittedTitle(text, metrics, width) : metrics.elidedText(text, Qt::ElideMiddle, width);
        painter.drawText(strip.adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft, shown);
        top += kBannerLine;
    };
    if (!title.isEmpty()) line(title, QColor(235, 235, 235), true, true);
    if (!banner_.isEmpty()) line(banner_, kBannerColour, false, false);
}

}  // namespace crawlerlab::gui

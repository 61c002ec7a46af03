// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/reports/widget_export.h"

#include <QCoreApplication>
#include <QPainter>
#include <QWidget>
#include <algorithm>

#include "app/export/picture_export.h"

namespace crawlerlab::gui {

namespace {
// A class for lupdate to see the context of the tr() calls below (a free tr() would be "crawlerlab::gui").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::gui::WidgetExport)
};

// The widget painted once by `render`, without its window behind it, filling `target` (scaled on a PDF's page).
void paint(QWidget& widget, QPainter& painter, const QRectF& target) {
    const double scale = std::min(target.width() / double(widget.width()), target.height() / double(widget.height()));
    if (scale != 1.0) painter.scale(scale, scale);
    widget.render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
}

}  // namespace

bool exportWidget(QWidget& widget, const QString& path, QString* error) {
    const QSize size = widget.size();
    if (size.isEmpty()) {
        if (error) *error = path + QStringLiteral(": ") + Text::tr("the view has no size (is it shown?)");
        return false;
    }
    return exportPicture(
        path, size, [&widget](QPainter& painter, const QRectF& target) { paint(widget, painter, target); }, error);
}

}  // namespace crawlerlab::gui

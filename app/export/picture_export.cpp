// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/export/picture_export.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <cmath>

#include "sdk/atomic_save.h"

namespace crawlerlab {

namespace {

// A class for lupdate to see the context of the tr() calls below (a free tr() would be "crawlerlab").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::PictureExport)
};

// Painted between begin() and end() of one painter on `device`, into the whole device; false when the device
// would not paint. Antialiasing is for pixels: SVG and PDF are drawn by their viewer.
bool paintOnto(QPaintDevice& device, const PaintPicture& paint, bool antialias, double scale = 1) {
    QPainter painter;
    if (!painter.begin(&device)) return false;
    if (antialias) painter.setRenderHint(QPainter::Antialiasing);
    const QRectF viewport(painter.viewport());
    painter.scale(scale, scale);
    paint(painter, QRectF(viewport.topLeft(), viewport.size() / scale));
    return painter.end();
}

// The picture's bytes in `format`, or an empty array and `why`.
QByteArray encode(PictureFormat format, const QSize& size, const PaintPicture& paint, const QString& title,
                  double pixelRatio, QString* why) {
    QBuffer bytes;
    bytes.open(QIODevice::WriteOnly);
    if (format == PictureFormat::Png) {
        if (!paintPicture(size, paint, pixelRatio).save(&bytes, "PNG")) *why = Text::tr("cannot encode the PNG");
    } else if (format == PictureFormat::Svg) {
        QSvgGenerator svg;
        svg.setOutputDevice(&bytes);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(title);
        if (!paintOnto(svg, paint, false) || bytes.data().isEmpty()) *why = Text::tr("cannot paint the SVG");
    } else {
        // One page of `size` in points, no margins, 72 dpi: the same picture as the SVG of that size.
        QPdfWriter pdf(&bytes);
        pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setResolution(72);
        pdf.setTitle(title);
        if (!paintOnto(pdf, paint, false) || bytes.data().isEmpty()) *why = Text::tr("cannot paint the PDF");
    }
    return why->isEmpty() ? bytes.data() : QByteArray();
}

}  // namespace

PictureFormat pictureFormatOf(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("png")) return PictureFormat::Png;
    if (suffix == QLatin1String("svg")) return PictureFormat::Svg;
    if (suffix == QLatin1String("pdf")) return PictureFormat::Pdf;
    return PictureFormat::Unknown;
}

QImage paintPicture(const QSize& size, const PaintPicture& paint, double pixelRatio) {
    pixelRatio = pixelRatio > 0 ? pixelRatio : 1;
    QImage image((QSizeF(size) * pixelRatio).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    paintOnto(image, paint, true, pixelRatio);
    // 96 dpi times the ratio: a document shows the picture at its size in points, only sharper.
    const int dotsPerMeter = static_cast<int>(std::lround(96 / 0.0254 * pixelRatio));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    return image;
}

bool exportPicture(const QString& path, const QSize& size, const PaintPicture& paint, QString* error,
                   const QString& title, double pixelRatio) {
    const PictureFormat format = pictureFormatOf(path);
    QString why;
    if (format == PictureFormat::Unknown)
        why = Text::tr("unknown format \"%1\" (expected .png, .svg or .pdf)").arg(QFileInfo(path).suffix().toLower());
    const QByteArray bytes = why.isEmpty() ? encode(format, size, paint, title, pixelRatio, &why) : QByteArray();
    if (why.isEmpty() && writeFileAtomically(path, bytes, &why)) return true;
    if (error) *error = path + QStringLiteral(": ") + why;
    return false;
}

}  // namespace crawlerlab

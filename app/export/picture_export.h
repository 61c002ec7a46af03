// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// One picture in the three formats the exports offer: whatever can paint itself with a QPainter (a chart's
// scene, a widget) is painted once into a QImage (PNG), through QSvgGenerator (SVG) or into a one-page
// QPdfWriter (PDF), in memory, and then saved atomically, so that a full disk cannot leave half a picture in
// place of the old one. The charts of crawlerlab-cli and the GUI's exports both go through here.
#include <QImage>
#include <QRectF>
#include <QSize>
#include <QString>
#include <functional>

QT_BEGIN_NAMESPACE
class QPainter;
QT_END_NAMESPACE

namespace crawlerlab {

/**
 * Paints the picture into `target`, in the painter's coordinates: the whole device, `size` pixels or points
 * (a PDF page may round it, so scale to `target` rather than assume `size`).
 */
using PaintPicture = std::function<void(QPainter& painter, const QRectF& target)>;

enum class PictureFormat { Png, Svg, Pdf, Unknown };

/** The format named by `path`'s suffix, in any case: .png, .svg or .pdf. */
PictureFormat pictureFormatOf(const QString& path);

/**
 * The picture painted once, antialiased, on white: an ARGB image of `size` times `pixelRatio` pixels (2: as sharp
 * as on a high-density screen, or in print), painted in the coordinates of `size`.
 */
QImage paintPicture(const QSize& size, const PaintPicture& paint, double pixelRatio = 1);

/**
 * Writes the picture to `path`, the format from its suffix; `title` goes into the SVG's and the PDF's
 * metadata, `pixelRatio` is the PNG's (paintPicture; SVG and PDF are vector drawings of `size`). Returns false
 * and sets `error` ("PATH: reason") when it cannot encode, paint or write it.
 */
bool exportPicture(const QString& path, const QSize& size, const PaintPicture& paint, QString* error,
                   const QString& title = QString(), double pixelRatio = 1);

}  // namespace crawlerlab

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A QChart rendered offscreen, without a window, into a QImage or exported as PNG, SVG or PDF (with
// app/export's exportPicture). Qt Charts needs a QApplication; call useOffscreenPlatformIfUnset() before
// making one in programs that may run without a display.
#include <QImage>
#include <QSize>
#include <QString>

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace crawlerlab::charts {

/** Sets QT_QPA_PLATFORM=offscreen unless it is set: charts then render the same with or without X. */
void useOffscreenPlatformIfUnset();

/** The chart laid out at `size` and painted into an ARGB image. The chart's plotArea() is then valid. */
QImage renderChart(QChart* chart, const QSize& size);

/**
 * Writes the chart to `path`, the format from its suffix: .png, .svg or .pdf. Returns false and sets `error`
 * ("PATH: reason") when it cannot.
 */
bool exportChart(QChart* chart, const QString& path, const QSize& size, QString* error);

}  // namespace crawlerlab::charts

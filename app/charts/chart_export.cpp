// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The chart is put in a QGraphicsScene of its own and the scene painted: no QChartView, no window, so
// the same code works in the CLI on a server and in the GUI's export menu.
#include "chart_export.h"

#include <QApplication>
#include <QBuffer>
#include <QChart>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <functional>

#include "sdk/atomic_save.h"

namespace crawlerlab::charts {

namespace {

// A class for lupdate to see the context of the tr() calls below (a free tr() would be "crawlerlab::charts").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::charts)
};

// Lays the chart out at `size` in a scene, paints it with `paint`, and gives the chart back to its owner.
void withScene(QChart* chart, const QSize& size, const std::function<void(QGraphicsScene&)>& paint) {
    QGraphicsScene scene;
    QGraphicsScene* previous = chart->scene();
    if (previous) previous->removeItem(chart);
    scene.addItem(chart);
    chart->setGeometry(QRectF(QPointF(0, 0), QSizeF(size)));
    scene.setSceneRect(QRectF(QPointF(0, 0), QSizeF(size)));
    // The chart lays out its axes and series on posted layout requests.
    QCoreApplication::processEvents();
    paint(scene);
    scene.removeItem(chart);
    if (previous) previous->addItem(chart);
}

}  // namespace

void useOffscreenPlatformIfUnset() {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
}

QImage renderChart(QChart* chart, const QSize& size) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    withScene(chart, size, [&](QGraphicsScene& scene) {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        scene.render(&painter, QRectF(image.rect()), scene.sceneRect());
    });
    return image;
}

bool exportChart(QChart* chart, const QString& path, const QSize& size, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    auto fail = [&](const QString& why) {
        if (error) *error = path + QStringLiteral(": ") + why;
        return false;
    };
    // Painted into memory first, so that a full disk cannot leave half a picture in place of the old one.
    auto save = [&](const QByteArray& data) {
        QString reason;
        return writeFileAtomically(path, data, &reason) || fail(reason);
    };
    if (suffix == QLatin1String("png")) {
        QBuffer png;
        png.open(QIODevice::WriteOnly);
        if (!renderChart(chart, size).save(&png, "PNG")) return fail(Text::tr("cannot encode the PNG"));
        return save(png.data());
    }
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        QBuffer text;
        svg.setOutputDevice(&text);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(chart->title());
        withScene(chart, size, [&](QGraphicsScene& scene) {
            QPainter painter;
            if (!painter.begin(&svg)) return;
            scene.render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), scene.sceneRect());
            painter.end();
        });
        if (text.data().isEmpty()) return fail(Text::tr("cannot paint the SVG"));
        return save(text.data());
    }
    if (suffix == QLatin1String("pdf")) {
        QBuffer bytes;
        bytes.open(QIODevice::WriteOnly);
        QPdfWriter pdf(&bytes);
        setOnePagePdf(pdf, size);
        pdf.setTitle(chart->title());
        bool painted = false;
        withScene(chart, size, [&](QGraphicsScene& scene) {
            QPainter painter;
            if (!painter.begin(&pdf)) return;
            scene.render(&painter, QRectF(painter.viewport()), scene.sceneRect());
            painted = painter.end();
        });
        if (!painted) return fail(Text::tr("cannot paint the PDF"));
        return save(bytes.data());
    }
    return fail(Text::tr("unknown chart format \"%1\" (expected .png, .svg or .pdf)").arg(suffix));
}

void setOnePagePdf(QPdfWriter& pdf, const QSize& size) {
    pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(72);
}

}  // namespace crawlerlab::charts

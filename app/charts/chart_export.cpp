// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The chart is put in a QGraphicsScene of its own and the scene painted: no QChartView, no window, so
// the same code works in the CLI on a server and in the GUI's export menu. The formats and the atomic save
// are app/export's, shared with the GUI's widgets.
#include "app/charts/chart_export.h"

#include <QApplication>
#include <QChart>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QPainter>
#include <functional>

#include "app/export/picture_export.h"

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

// The laid-out scene painted over the whole target, whichever device that is.
PaintPicture paintScene(QGraphicsScene& scene) {
    return [&scene](QPainter& painter, const QRectF& target) { scene.render(&painter, target, scene.sceneRect()); };
}

}  // namespace

void useOffscreenPlatformIfUnset() {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
}

QImage renderChart(QChart* chart, const QSize& size) {
    QImage image;
    withScene(chart, size, [&](QGraphicsScene& scene) { image = paintPicture(size, paintScene(scene)); });
    return image;
}

bool exportChart(QChart* chart, const QString& path, const QSize& size, QString* error) {
    if (pictureFormatOf(path) == PictureFormat::Unknown) {
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (error)
            *error = path + QStringLiteral(": ") +
                     Text::tr("unknown chart format \"%1\" (expected .png, .svg or .pdf)").arg(suffix);
        return false;
    }
    bool ok = false;
    withScene(chart, size,
              [&](QGraphicsScene& scene) { ok = exportPicture(path, size, paintScene(scene), error, chart->title()); });
    return ok;
}

}  // namespace crawlerlab::charts

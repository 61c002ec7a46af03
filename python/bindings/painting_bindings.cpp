// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The crawler as an RGB array for Gymnasium's render(): the SDK's crawler painter (the GUI's robot view and
// `crawlerlab-cli render` use the same) on a QImage.
#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include "bindings.h"
#include "sdk/painting/crawler_painter.h"
#include "sdk/plugin/environment.h"

namespace py = pybind11;

namespace crawlerlab::python_module {

namespace {

// The painter writes text (the counter, the ground's scale), and Qt's fonts need a QGuiApplication. A Python
// process has none: one is made on first use, on the offscreen platform, since nothing is shown on a screen.
void ensureGuiApplication() {
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance())) return;
    if (QCoreApplication::instance())
        raiseValueError(QStringLiteral("render(): this process has a Qt application without a GUI, so the crawler "
                                       "cannot be painted"));
    static int argc = 3;
    static char name[] = "crawlerlab", platform[] = "-platform", offscreen[] = "offscreen";
    static char* argv[] = {name, platform, offscreen, nullptr};
    static QGuiApplication* application = new QGuiApplication(argc, argv);  // lives as long as the process
    (void)application;
}

}  // namespace

void bindPainting(py::module_& m) {
    m.def(
        "render_crawler",
        [](const py::handle& environment, core::StateId state, int action, double bodyX, double t, int width,
           int height, const QString& caption) {
            const EnvironmentAnimation* animation = environmentOf(environment).animation();
            if (!animation) raiseValueError(QStringLiteral("this environment has no crawler to draw"));
            if (width < 16 || height < 16 || width > 4096 || height > 4096)
                raiseValueError(QStringLiteral("render size %1x%2: expected 16 to 4096 pixels a side").arg(width).arg(height));
            ensureGuiApplication();
            QImage image(width, height, QImage::Format_RGB888);
            image.fill(Qt::white);
            {
                QPainter painter(&image);
                painter.setRenderHint(QPainter::Antialiasing);
                CrawlerPainter::paint(painter, animation->scene(state, action, bodyX, t), QRectF(0, 0, width, height),
                                      caption);
            }
            py::array_t<uint8_t> pixels({height, width, 3});
            auto out = pixels.mutable_unchecked<3>();
            for (int y = 0; y < height; ++y) {
                const uchar* line = image.constScanLine(y);
                for (int x = 0; x < width; ++x)
                    for (int c = 0; c < 3; ++c) out(y, x, c) = line[x * 3 + c];
            }
            return pixels;
        },
        py::arg("environment"), py::arg("state"), py::arg("action"), py::arg("body_x"), py::arg("t"),
        py::arg("width"), py::arg("height"), py::arg("caption"),
        "The crawler of `environment` a fraction t through the move from `state` by `action` (-1: standing), as an "
        "RGB array of height x width x 3.");
}

}  // namespace crawlerlab::python_module

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// crawlerlab_render_icon SVG SIZE PNG: the application icon as a SIZE x SIZE bitmap, for the icon theme's
// fixed sizes (packaging/CMakeLists.txt renders them at build time, so they always match the SVG).
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>

int main(int argc, char** argv) {
    QGuiApplication application(argc, argv);
    const QStringList args = QGuiApplication::arguments();
    bool ok = false;
    const int size = args.size() == 4 ? args[2].toInt(&ok) : 0;
    if (!ok || size < 1 || size > 4096) {
        std::fprintf(stderr, "usage: crawlerlab_render_icon SVG SIZE PNG (SIZE from 1 to 4096)\n");
        return 2;
    }
    QSvgRenderer svg(args[1]);
    if (!svg.isValid()) {
        std::fprintf(stderr, "crawlerlab_render_icon: %s is not a readable SVG\n", qPrintable(args[1]));
        return 1;
    }
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    svg.render(&painter);
    painter.end();
    if (!QDir().mkpath(QFileInfo(args[3]).absolutePath()) || !image.save(args[3], "PNG")) {
        std::fprintf(stderr, "crawlerlab_render_icon: cannot write %s\n", qPrintable(args[3]));
        return 1;
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The one picture exporter (app/export) on a paint callback of its own: the left half red, the right half
// white. Each format is read back (the PNG's pixels, the SVG rendered by QSvgRenderer, the PDF's page box),
// the callback is given the whole picture to paint into, and an unknown suffix writes nothing.
#include "app/export/picture_export.h"

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>

#include "gui_test_support.h"

namespace crawlerlab::testing {

namespace {
const QSize kSize(200, 100);

struct HalfRed {
    QList<QRectF> targets;  // what each call was given
    PaintPicture paint() {
        return [this](QPainter& painter, const QRectF& target) {
            targets.append(target);
            painter.fillRect(QRectF(target.topLeft(), QSizeF(target.width() / 2, target.height())), Qt::red);
        };
    }
};

void expectHalfRed(const QImage& image) {
    ASSERT_EQ(image.size(), kSize);
    EXPECT_EQ(image.pixelColor(20, 50), QColor(Qt::red));
    EXPECT_EQ(image.pixelColor(180, 50), QColor(Qt::white));
}
}  // namespace

TEST(PictureExport, PngSvgAndPdfShowWhatTheCallbackPaints) {
    QTemporaryDir dir;
    HalfRed picture;
    QString error;
    for (const char* suffix : {"png", "svg", "pdf"}) {
        const QString path = dir.filePath(QStringLiteral("half.") + suffix);
        ASSERT_TRUE(exportPicture(path, kSize, picture.paint(), &error, QStringLiteral("Half red")))
            << error.toStdString();
    }
    ASSERT_EQ(picture.targets.size(), 3);
    for (const QRectF& target : picture.targets) EXPECT_EQ(target, QRectF(0, 0, 200, 100));

    expectHalfRed(QImage(dir.filePath(QStringLiteral("half.png"))));
    QSvgRenderer svg(dir.filePath(QStringLiteral("half.svg")));
    ASSERT_TRUE(svg.isValid());
    EXPECT_EQ(svg.viewBox(), QRect(QPoint(0, 0), kSize));
    QImage rendered(kSize, QImage::Format_ARGB32);
    rendered.fill(Qt::white);
    QPainter painter(&rendered);
    svg.render(&painter);
    painter.end();
    expectHalfRed(rendered);

    QFile pdf(dir.filePath(QStringLiteral("half.pdf")));
    ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF"));
    // One page of the picture's size in points.
    const QRegularExpressionMatch page =
        QRegularExpression(QStringLiteral("/MediaBox \\[0 0 ([0-9.]+) ([0-9.]+)\\]")).match(QString::fromLatin1(bytes));
    ASSERT_TRUE(page.hasMatch());
    EXPECT_DOUBLE_EQ(page.captured(1).toDouble(), 200);
    EXPECT_DOUBLE_EQ(page.captured(2).toDouble(), 100);
    EXPECT_EQ(bytes.count("/MediaBox"), 1) << "one page";
}

TEST(PictureExport, TheImageIsTheSamePictureAsThePng) {
    HalfRed picture;
    expectHalfRed(paintPicture(kSize, picture.paint()));
}

TEST(PictureExport, AnUnknownFormatIsNamedAndWritesNothing) {
    QTemporaryDir dir;
    HalfRed picture;
    const QString path = dir.filePath(QStringLiteral("half.bmpx"));
    QString error;
    EXPECT_FALSE(exportPicture(path, kSize, picture.paint(), &error));
    EXPECT_EQ(error, path + QStringLiteral(": unknown format \"bmpx\" (expected .png, .svg or .pdf)"));
    EXPECT_TRUE(picture.targets.isEmpty());
    EXPECT_FALSE(QFile::exists(path));
}

}  // namespace crawlerlab::testing

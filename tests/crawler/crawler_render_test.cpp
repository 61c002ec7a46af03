// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Headless rendering: `crawlerlab-cli render` draws a learned gait frame by frame, and the frames show the
// arm touching the ground exactly where the model says the tip is on the ground, and nowhere else. The test
// finds the contact by the painter's highlight colour, which nothing else is painted in.
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <cmath>
#include <vector>

#include "crawler_test_support.h"
#include "sdk/painting/crawler_painter.h"
#include "sdk/planning.h"

using namespace crawlerlab;
using namespace crawlerlab::core;

namespace {
const int kSteps = 24;
const int kFramesPerStep = 3;
const QSize kSize(480, 270);

struct ContactPixels {
    int count = 0;
    double meanX = 0, meanY = 0;
};

ContactPixels contactPixels(const QImage& image) {
    const QRgb wanted = CrawlerPainter::contactColour().rgb();
    ContactPixels found;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.pixel(x, y) == wanted) {
                ++found.count;
                found.meanX += x;
                found.meanY += y;
            }
    if (found.count > 0) {
        found.meanX /= found.count;
        found.meanY /= found.count;
    }
    return found;
}

struct Frame {
    StateId state;
    int action;
    double bodyX;
    double t;
};

// The gait the render should show, followed independently through the plugin's model and animation.
std::vector<Frame> expectedFrames(Environment& crawler) {
    PlannerOptions options;
    options.gamma = 0.9f;
    const PlanReport plan = planWorld(*crawler.model(), options);
    std::vector<Frame> frames;
    StateId s = crawler.reset();
    double x = 0;
    for (int step = 0; step < kSteps; ++step) {
        const int a = firstAction(plan.policy[s]);
        for (int k = 0; k < kFramesPerStep; ++k) frames.push_back({s, a, x, static_cast<double>(k) / kFramesPerStep});
        x += crawler.animation()->displacement(s, a);
        s = intendedOutcome(crawler.model()->view(), s, a).next;
    }
    return frames;
}
}  // namespace

TEST(CrawlerRender, TheFramesShowTheTipOnTheGroundExactlyWhereTheModelSaysItIs) {
    std::unique_ptr<PluginRegistry> registry = crawlerlab::testing::crawlerRegistry();
    std::unique_ptr<Environment> crawler = crawlerlab::testing::kinematicCrawler(*registry, "carpet");
    ASSERT_NE(crawler, nullptr);
    const std::vector<Frame> frames = expectedFrames(*crawler);

    QTemporaryDir dir;
    QProcess cli;
    cli.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
              {"render", "crawler:carpet", "--frames", dir.path(), "--steps", QString::number(kSteps),
               "--frames-per-step", QString::number(kFramesPerStep), "--size", "480x270"});
    ASSERT_TRUE(cli.waitForFinished(60000));
    ASSERT_EQ(cli.exitCode(), 0) << cli.readAllStandardError().toStdString();

    const QRectF target(QPointF(0, 0), QSizeF(kSize));
    int grounded = 0, lifted = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
        const QString file = dir.filePath(QString("frame-%1.png").arg(i + 1, 4, 10, QChar('0')));
        const QImage image(file);
        ASSERT_FALSE(image.isNull()) << file.toStdString();
        ASSERT_EQ(image.size(), kSize);
        const Frame& f = frames[i];
        const CrawlerScene scene = crawler->animation()->scene(f.state, f.action, f.bodyX, f.t);
        const QTransform view = CrawlerPainter::worldToView(scene, target);
        const QPointF tip = view.map(QPointF(scene.pose.tip.x, scene.pose.tip.z));
        const double groundY = view.map(QPointF(0, scene.groundZ())).y();
        const ContactPixels contact = contactPixels(image);
        if (scene.pose.contact) {
            ++grounded;
            EXPECT_GE(contact.count, 20) << "frame " << i + 1 << ": the model has the tip on the ground";
            EXPECT_NEAR(contact.meanX, tip.x(), 1.5) << "frame " << i + 1;
            EXPECT_NEAR(contact.meanY, tip.y(), 1.5) << "frame " << i + 1;
            EXPECT_NEAR(contact.meanY, groundY, 2.0) << "frame " << i + 1 << ": the contact is on the ground line";
        } else {
            ++lifted;
            EXPECT_EQ(contact.count, 0) << "frame " << i + 1 << ": the model has the tip in the air";
        }
    }
    // The gait both pushes and lifts, so both halves of the check ran.
    EXPECT_GT(grounded, 0);
    EXPECT_GT(lifted, 0);

    // The manifest names the same states, frame by frame.
    QFile manifest(dir.filePath("frames.csv"));
    ASSERT_TRUE(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
    const QList<QByteArray> lines = manifest.readAll().trimmed().split('\n');
    ASSERT_EQ(lines.size(), static_cast<int>(frames.size()) + 1);
    for (size_t i = 0; i < frames.size(); ++i) {
        const QList<QByteArray> cells = lines[static_cast<int>(i) + 1].split(',');
        EXPECT_EQ(cells[2].toInt() * crawler->cols() + cells[3].toInt(), frames[i].state) << "frame " << i + 1;
        EXPECT_EQ(
            cells[9].toInt() == 1,
            crawler->animation()->scene(frames[i].state, frames[i].action, frames[i].bodyX, frames[i].t).pose.contact);
    }
}

// The contact sheet goes through the one picture exporter: the format follows the suffix, a suffix it cannot
// write is a usage error before any work, and the PNG has one tile per step of the cycle.
TEST(CrawlerRender, TheSheetIsWrittenInTheFormatItsSuffixNames) {
    QTemporaryDir dir;
    const auto render = [&](const QString& sheet) {
        QProcess cli;
        cli.start(QStringLiteral(CRAWLERLAB_BINARY_DIR "/bin/crawlerlab-cli"),
                  {"render", "crawler:carpet", "--sheet", dir.filePath(sheet), "--size", "160x90"});
        EXPECT_TRUE(cli.waitForFinished(60000));
        return std::make_pair(cli.exitCode(), QString::fromUtf8(cli.readAllStandardError()));
    };
    const auto head = [&](const QString& sheet, int n) {
        QFile file(dir.filePath(sheet));
        return file.open(QIODevice::ReadOnly) ? file.read(n) : QByteArray();
    };
    ASSERT_EQ(render("sheet.png").first, 0);
    const QImage png(dir.filePath("sheet.png"));
    ASSERT_FALSE(png.isNull());
    EXPECT_EQ(png.height() % 90, 0);
    EXPECT_EQ(png.width() % 160, 0);
    ASSERT_EQ(render("sheet.svg").first, 0);
    EXPECT_TRUE(head("sheet.svg", 400).contains("<svg"));
    ASSERT_EQ(render("sheet.PDF").first, 0);
    EXPECT_EQ(head("sheet.PDF", 5), QByteArray("%PDF-"));
    const auto [code, error] = render("sheet.bmp");
    EXPECT_EQ(code, 2);
    EXPECT_TRUE(error.contains("sheet.bmp")) << error.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath("sheet.bmp")));
}

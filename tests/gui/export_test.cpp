// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// File → Export writes the learning curves and the value table as PNG, SVG and PDF that read back,
// the metric log as CSV, and the policy with V and Q as JSON and CSV; and the user guide's screenshots of them.
#include <QAbstractAxis>
#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>

#include "app/gui/reports/experiment_dialog.h"
#include "app/gui/reports/exports.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/window/screenshot_writer.h"
#include "app/gui/world/world_document.h"
#include "app/gui/world/world_files.h"
#include "gui_test_support.h"
#include "lesson_driver.h"

namespace crawlerlab::gui::testing {

namespace {
void expectReadable(const QString& path) {
    SCOPED_TRACE(path.toStdString());
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    ASSERT_GT(bytes.size(), 100);
    if (path.endsWith(QLatin1String(".png"))) {
        QImage image;
        EXPECT_TRUE(image.load(path));
        EXPECT_GT(image.width(), 100);
    } else if (path.endsWith(QLatin1String(".svg"))) {
        QSvgRenderer svg(path);
        ASSERT_TRUE(svg.isValid());
        // Rendered back, it is a picture, not an empty page.
        QImage image(svg.defaultSize(), QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        svg.render(&painter);
        painter.end();
        int inked = 0;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3) inked += image.pixelColor(x, y).lightness() < 200;
        EXPECT_GT(inked, 50);
        if (qEnvironmentVariableIsSet("GUI3_KEEP")) image.save(path + QStringLiteral(".png"));
    } else {
        EXPECT_TRUE(bytes.startsWith("%PDF"));
        EXPECT_TRUE(bytes.trimmed().endsWith("%%EOF"));
    }
}
}  // namespace

TEST_F(GuiTest, ChartsAndTheValueTableExportToPngSvgAndPdf) {
    window->curvesDock()->show();
    runner().run(3000);
    settle();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    for (const char* suffix : {"png", "svg", "pdf"}) {
        ASSERT_TRUE(
            window->exports()->exportCurves(dir.filePath(QStringLiteral("curves")), QString::fromLatin1(suffix)));
        for (int c = 0; c < LearningCurvesPanel::ChartCount; ++c)
            expectReadable(
                dir.filePath(QStringLiteral("curves-%1.%2")
                                 .arg(LearningCurvesPanel::chartKey(LearningCurvesPanel::Chart(c)), suffix)));
        const QString table = dir.filePath(QStringLiteral("table.") + suffix);
        ASSERT_TRUE(window->exports()->exportValueTable(table));
        expectReadable(table);
    }
    // The reward chart's PNG shows its line: some pixels in the series' blue.
    QImage png(dir.filePath(QStringLiteral("curves-reward.png")));
    int blue = 0;
    for (int y = 0; y < png.height(); y += 2)
        for (int x = 0; x < png.width(); x += 2) {
            const QColor c = png.pixelColor(x, y);
            blue += c.blue() > 150 && c.red() < 60 && c.green() > 80 && c.green() < 150;
        }
    EXPECT_GT(blue, 20);
    // The charts go back to their views after an export, drawn as before.
    QApplication::processEvents();
    const QImage shown = window->curves()->view(LearningCurvesPanel::Reward)->grab().toImage();
    int shownBlue = 0;
    for (int y = 0; y < shown.height(); ++y)
        for (int x = 0; x < shown.width(); ++x) {
            const QColor c = shown.pixelColor(x, y);
            shownBlue += c.blue() > 150 && c.red() < 60 && c.green() > 80 && c.green() < 150;
        }
    EXPECT_GT(shownBlue, 20);
    EXPECT_EQ(window->curves()->chart(LearningCurvesPanel::Reward)->scene(),
              window->curves()->view(LearningCurvesPanel::Reward)->scene());
    if (qEnvironmentVariableIsSet("GUI3_KEEP")) {
        dir.setAutoRemove(false);
        shown.save(dir.filePath(QStringLiteral("shown.png")));
        std::printf("kept %s\n", qPrintable(dir.path()));
    }
    EXPECT_FALSE(window->exports()->exportValueTable(dir.filePath(QStringLiteral("table.bmpx"))));
}

TEST_F(GuiTest, AnExportedChartHasAxisTitlesAndReadableLabels) {
    window->curvesDock()->show();
    runner().run(3000);
    settle();
    QTemporaryDir dir;
    ASSERT_TRUE(window->exports()->exportCurves(dir.filePath(QStringLiteral("curves")), QStringLiteral("svg")));
    QFile file(dir.filePath(QStringLiteral("curves-cumulative.svg")));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(file.readAll());
    EXPECT_TRUE(svg.contains(QStringLiteral(">step<"))) << "no x axis title";
    EXPECT_TRUE(svg.contains(QStringLiteral(">distance (encoder counts)<"))) << "no y axis title";
    // Every text of the picture (900x560) at 11 points or more: the dock's 7.5 cannot be read on a slide.
    const QRegularExpression fontSize(QStringLiteral("<text [^>]*font-size=\"([0-9.]+)\""));
    int texts = 0;
    for (auto it = fontSize.globalMatch(svg); it.hasNext(); ++texts) EXPECT_GE(it.next().captured(1).toDouble(), 11);
    EXPECT_GT(texts, 3);
    // The dock's chart is as it was: no axis titles, small labels.
    QChart* shown = window->curves()->chart(LearningCurvesPanel::Cumulative);
    for (QAbstractAxis* axis : shown->axes()) {
        EXPECT_TRUE(axis->titleText().isEmpty());
        EXPECT_LT(axis->labelsFont().pointSizeF(), 9);
    }
}

// In a projector's window the dock's charts are small and have few ticks; the exported chart is larger, but it
// shows the numbers the window shows: the same labels, none elided to "…", the same range for ε.
TEST_F(GuiTest, AnExportedChartShowsTheNumbersTheWindowShows) {
    window->resize(1024 - 8, 768 - 40);
    ASSERT_TRUE(window->chooseAlgorithm(QStringLiteral("qlearning")));
    window->curvesDock()->show();
    runner().run(20000);
    settle();
    window->refreshNow();
    processFor(300);
    QTemporaryDir dir;
    LearningCurvesPanel& curves = *window->curves();
    for (auto which : {LearningCurvesPanel::Reward, LearningCurvesPanel::Epsilon}) {
        const QString key = LearningCurvesPanel::chartKey(which);
        SCOPED_TRACE(key.toStdString());
        auto* y = qobject_cast<QCategoryAxis*>(curves.chart(which)->axes(Qt::Vertical).value(0));
        auto* x = qobject_cast<QCategoryAxis*>(curves.chart(which)->axes(Qt::Horizontal).value(0));
        ASSERT_TRUE(x && y);
        QStringList shown = x->categoriesLabels() + y->categoriesLabels();
        shown.removeDuplicates();
        shown.sort();
        const QString path = dir.filePath(key + QStringLiteral(".svg"));
        QString error;
        ASSERT_TRUE(curves.exportChart(which, path, &error)) << error.toStdString();
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        const QString svg = QString::fromUtf8(file.readAll());
        EXPECT_FALSE(svg.contains(QChar(0x2026))) << "an elided label in the export";
        // The numbers among the picture's texts are the window's tick labels, no more and no fewer.
        const QRegularExpression number(QStringLiteral(">\\s*(-?[0-9][0-9.]*[kMG]?)\\s*<"));
        QStringList exported;
        for (auto it = number.globalMatch(svg); it.hasNext();) exported << it.next().captured(1);
        exported.removeDuplicates();
        exported.sort();
        EXPECT_EQ(exported.join(' ').toStdString(), shown.join(' ').toStdString());
    }
}

// The exported table's caption names the world that learns as the title bar does: an edited copy of the flat
// preset saved as myrough.world.json keeps the preset's name, and its file's name says which copy it is.
TEST_F(GuiTest, TheExportedTablesCaptionNamesTheWorldAsTheTitleDoes) {
    window->worldDocument()->setReward(4, 4, core::Up, 2.5);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("myrough.world.json"));
    ASSERT_TRUE(window->worldFiles()->saveTo(path));
    ASSERT_TRUE(window->openWorld(path));
    ASSERT_TRUE(window->windowTitle().startsWith(QStringLiteral("Flat surface (myrough.world.json)")))
        << window->windowTitle().toStdString();
    EXPECT_TRUE(window->exports()->valueTableTitle().startsWith(QStringLiteral("Flat surface (myrough.world.json) · ")))
        << window->exports()->valueTableTitle().toStdString();
}

TEST_F(GuiTest, MetricsAndPolicyExportToCsvAndJson) {
    runner().run(500);
    settle();
    QTemporaryDir dir;
    const QString metrics = dir.filePath(QStringLiteral("metrics.csv"));
    ASSERT_TRUE(window->exports()->exportMetricsCsv(metrics));
    QFile file(metrics);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().trimmed().split('\n');
    ASSERT_EQ(lines.size(), 501);
    EXPECT_EQ(lines[0], "step,row,col,action,reward,cumulative_reward,moving_average,epsilon,residual");
    EXPECT_TRUE(lines[1].startsWith("1,"));
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("metrics-episodes.csv"))));

    const QString json = dir.filePath(QStringLiteral("policy.json"));
    ASSERT_TRUE(window->exports()->exportPolicy(json));
    QFile jsonFile(json);
    ASSERT_TRUE(jsonFile.open(QIODevice::ReadOnly));
    const QJsonObject policy = QJsonDocument::fromJson(jsonFile.readAll()).object();
    EXPECT_TRUE(policy.contains(QStringLiteral("policy")));
    const QString csv = dir.filePath(QStringLiteral("policy.csv"));
    ASSERT_TRUE(window->exports()->exportPolicy(csv));
    QFile csvFile(csv);
    ASSERT_TRUE(csvFile.open(QIODevice::ReadOnly));
    EXPECT_EQ(csvFile.readAll().trimmed().split('\n').size(), 26);  // header and the 25 cells of the 5x5 crawler
}

// A name typed without a suffix gets the suffix of the filter chosen in the dialog, as Save world adds its own:
// "vt" with "SVG drawing" chosen is vt.svg, not a refusal of the format "".
TEST_F(GuiTest, AnExportNamedWithoutASuffixTakesTheChosenFiltersSuffix) {
    runner().run(200);
    settle();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QString refused;
    QObject::connect(window->exports(), &Exports::errorOccurred, window.get(), [&](const QString& e) { refused = e; });
    whenDialogOpens([&](QWidget* dialog) {
        choose(dialog->findChild<QComboBox*>(QStringLiteral("fileTypeCombo")), QStringLiteral("SVG drawing (*.svg)"));
        answerFileDialog(dialog, dir.filePath(QStringLiteral("vt")));
    });
    chooseMenu(*window, QStringLiteral("&File"), QStringLiteral("&Value table…"), QStringLiteral("&Export…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(dir.filePath(QStringLiteral("vt.svg"))) || !refused.isEmpty(); },
                        10000));
    EXPECT_TRUE(refused.isEmpty()) << refused.toStdString();
    expectReadable(dir.filePath(QStringLiteral("vt.svg")));
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("vt"))));

    // The policy's first filter, JSON, the dialog's default.
    whenDialogOpens([&](QWidget* dialog) { answerFileDialog(dialog, dir.filePath(QStringLiteral("policy"))); });
    chooseMenu(*window, QStringLiteral("&File"), QStringLiteral("&Policy, V and Q…"), QStringLiteral("&Export…"));
    ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(dir.filePath(QStringLiteral("policy.json"))); }, 10000))
        << refused.toStdString();
    EXPECT_TRUE(refused.isEmpty()) << refused.toStdString();
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

TEST_F(GuiTest, ReportScreenshotsShowTheCurvesAndAFinishedExperiment) {
    QTemporaryDir dir;
    ScreenshotWriter writer(*window);
    QString error;
    ASSERT_TRUE(writer.writeReports(dir.path(), &error)) << error.toStdString();
    ASSERT_EQ(writer.written().size(), 2);
    for (const QString& path : writer.written()) expectReadable(path);
    const QImage curves(dir.filePath(QStringLiteral("learning-curves.png")));
    EXPECT_GT(curves.width(), 900);  // the dock spans the table's column, under it
    ASSERT_TRUE(window->experimentDialog()->results());
    EXPECT_EQ(window->experimentDialog()->results()->runs.size(), 50u);
}

// The exported charts cut their last x label ("15M" to "15"): it was centred on the plot's right edge with half of
// it past the picture's. No ink of the labels in the picture's last pixels.
TEST_F(GuiTest, AnExportedChartKeepsItsLastXLabelWhole) {
    window->curvesDock()->show();
    runner().run(3000);
    settle();
    window->refreshNow();
    processFor(200);
    QTemporaryDir dir;
    for (auto which : {LearningCurvesPanel::Reward, LearningCurvesPanel::Cumulative}) {
        const QString path = dir.filePath(LearningCurvesPanel::chartKey(which) + QStringLiteral(".png"));
        QString error;
        ASSERT_TRUE(window->curves()->exportChart(which, path, &error)) << error.toStdString();
        const QImage image(path);
        ASSERT_FALSE(image.isNull());
        // The strip of the x labels, its last 10 pixels: the old export's "3000" had "300" there, cut at the edge.
        int darkAtTheEdge = 0;
        for (int y = image.height() * 4 / 5; y < image.height(); ++y)
            for (int x = image.width() - 10; x < image.width(); ++x)
                if (qGray(image.pixel(x, y)) < 160) ++darkAtTheEdge;
        EXPECT_EQ(darkAtTheEdge, 0) << path.toStdString();
    }
}

}  // namespace crawlerlab::gui::testing

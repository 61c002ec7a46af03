// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// The user guide's screenshots of the reports: the learning-curves dock and the experiment dialog with results.
#include <QApplication>
#include <QDir>
#include <QDockWidget>

#include "app/gui/reports/experiment_dialog.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/window/main_window.h"
#include "app/gui/window/screenshot_writer.h"

namespace crawlerlab::gui {

namespace {
// The classroom default after this many steps: the reward's moving average has climbed to the optimal gait's.
const long long kCurveSteps = 6000;
}  // namespace

bool ScreenshotWriter::writeReports(const QString& directory, QString* error) {
    if (!QDir().mkpath(directory)) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "cannot create %1").arg(directory);
        return false;
    }
    const QDir dir(directory);
    if (!window_.startDefault(QStringLiteral("preset:flat"), QStringLiteral("valueiteration"))) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "the classroom default does not start");
        return false;
    }
    window_.resize(1280, 800);
    window_.show();
    window_.curvesDock()->show();
    window_.resizeDocks({window_.curvesDock()}, {330}, Qt::Vertical);
    runSteps(kCurveSteps);
    window_.refreshNow();
    QApplication::processEvents();
    if (!save(*window_.curvesDock(), dir.filePath(QStringLiteral("learning-curves.png")), error)) return false;

    // The paper's first class experiment, smaller: five γ values over ten seeds.
    ExperimentDialog& dialog = *window_.experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.5, 0.8, 0.9, 0.95, 0.99"), 10, 2000);
    dialog.show();
    if (!dialog.start()) {
        if (error) *error = QApplication::translate("ScreenshotWriter", "the experiment does not start");
        return false;
    }
    while (dialog.isRunning()) QApplication::processEvents(QEventLoop::AllEvents, 20);
    QApplication::processEvents();
    const bool saved = save(dialog, dir.filePath(QStringLiteral("experiment-dialog.png")), error);
    dialog.hide();
    window_.curvesDock()->hide();
    return saved;
}

}  // namespace crawlerlab::gui

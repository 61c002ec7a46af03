// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// What goes into reports: the learning-curves dock, Run → Experiment…, and File → Export (the exports
// themselves are app/gui/reports' Exports) for the curves and the value table (PNG, SVG, PDF), the metric log
// (CSV) and the learned policy with V and Q (JSON, CSV).
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QProgressBar>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>

#include "app/gui/reports/experiment_dialog.h"
#include "app/gui/reports/exports.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/window/main_window.h"
#include "app/gui/world/save_places.h"

namespace crawlerlab::gui {

namespace {

/**
 * `path` as typed, with the suffix of the file dialog's chosen `filter` ("PNG image (*.png)" gives png) when the
 * name has none: a name typed without one is meant in the format the dialog was set to, as Save world adds its.
 */
QString withFilterSuffix(const QString& path, const QString& filter) {
    if (path.isEmpty() || !QFileInfo(path).suffix().isEmpty()) return path;
    const int star = filter.indexOf(QLatin1String("(*."));
    if (star < 0) return path;
    const int end = filter.indexOf(QRegularExpression(QStringLiteral("[ );]")), star + 3);
    return path + QLatin1Char('.') + filter.mid(star + 3, end < 0 ? -1 : end - star - 3);
}

/**
 * The save dialog's path, with its chosen filter's suffix when the name typed has none. It starts with
 * `suggestedName` in the folder saved into last; the folder chosen is remembered.
 */
QString saveFileName(QWidget* parent, const QString& caption, const QString& filters, const QString& suggestedName) {
    QString filter;
    const QString path = withFilterSuffix(
        QFileDialog::getSaveFileName(parent, caption, suggestedSavePath(suggestedName), filters, &filter), filter);
    rememberSaveFolder(path);
    return path;
}

}  // namespace

void MainWindow::buildCurvesDock() {
    curves_ = new LearningCurvesPanel(this);
    curvesDock_ = new QDockWidget(tr("Learning curves"), this);
    curvesDock_->setObjectName(QStringLiteral("curvesDock"));
    curvesDock_->setWidget(curves_);
    addDockWidget(Qt::BottomDockWidgetArea, curvesDock_);
    // Shown from View → Learning curves: the table keeps its size on a projector. The curves gather the
    // rows while hidden, so showing them later shows the whole run.
    curvesDock_->hide();
    curvesDock_->toggleViewAction()->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    addAction(curvesDock_->toggleViewAction());
    connect(curvesDock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            curves_->pull(session_.runner(), session_.runner().snapshot().steps, session_.runner().snapshot().episodes,
                          true);
    });
}

QString MainWindow::exportName(const QString& what) const {
    // "flat-qlearning-value-table.png": the world, the algorithm and what is exported.
    const ParameterSet& parameters = session_.choice().environmentParameters;
    const QString source =
        parameters.value(QStringLiteral("world"), parameters.value(QStringLiteral("table"))).toString();
    return worldFileStem(*document_, source) + QLatin1Char('-') + fileNamePart(session_.choice().agentId) +
           QLatin1Char('-') + what;
}

void MainWindow::buildExportMenu(QMenu* file) {
    file->addSeparator();
    QMenu* menu = file->addMenu(tr("&Export…"));
    const QString pictures = tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
    connect(menu->addAction(tr("&Value table…")), &QAction::triggered, this, [this, pictures] {
        const QString path =
            saveFileName(this, tr("Export the value table"), pictures, exportName(QStringLiteral("value-table.png")));
        if (!path.isEmpty()) exports_->exportValueTable(path);
    });
    connect(menu->addAction(tr("&Learning curves…")), &QAction::triggered, this, [this, pictures] {
        const QString path = saveFileName(this, tr("Export the learning curves"), pictures,
                                          exportName(QStringLiteral("learning-curves.png")));
        if (path.isEmpty()) return;
        const QFileInfo info(path);
        exports_->exportCurves(info.dir().filePath(info.completeBaseName()), info.suffix().toLower());
    });
    menu->addSeparator();
    connect(menu->addAction(tr("&Metrics (CSV)…")), &QAction::triggered, this, [this] {
        const QString path =
            saveFileName(this, tr("Export the metrics"), tr("CSV (*.csv)"), exportName(QStringLiteral("metrics.csv")));
        if (!path.isEmpty()) exports_->exportMetricsCsv(path);
    });
    connect(menu->addAction(tr("&Policy, V and Q…")), &QAction::triggered, this, [this] {
        const QString path = saveFileName(this, tr("Export the policy, V and Q"), tr("JSON (*.json);;CSV (*.csv)"),
                                          exportName(QStringLiteral("policy.json")));
        if (!path.isEmpty()) exports_->exportPolicy(path);
    });
}

void MainWindow::buildExperimentAction(QMenu* run) {
    run->addSeparator();
    QAction* experiment = run->addAction(tr("&Experiment…"));
    experiment->setToolTip(tr("Sweep one parameter over values × seeds on every core, with mean and 95 % band"));
    connect(experiment, &QAction::triggered, this, [this] {
        ExperimentDialog* dialog = experimentDialog();
        dialog->show();
        dialog->raise();
    });
}

ExperimentDialog* MainWindow::experimentDialog() {
    if (experimentDialog_) return experimentDialog_;
    experimentDialog_ = new ExperimentDialog(session_.registry(), this);
    auto useWindowSetup = [this] {
        // The window's setup as an experiment; the dialog's form adds the sweep, seeds and steps.
        const SessionChoice& choice = session_.choice();
        ExperimentSpec base;
        base.name = QStringLiteral("current");
        base.environment = choice.environmentId;
        base.environmentParameters = choice.environmentParameters;
        base.algorithm = choice.agentId;
        base.algorithmParameters = choice.agentParameters;
        base.sweepKey = QStringLiteral("gamma");
        base.steps = 2000;
        const QString world = choice.environmentParameters.value(worldKey()).toString();
        // The names the window's boxes show (in the window's language), not the plugins' ids.
        const EnvironmentPlugin* environment = session_.registry().environmentPlugin(choice.environmentId);
        const AgentPlugin* agent = session_.registry().agentPlugin(choice.agentId);
        const QString environmentName = environment ? environment->name() : choice.environmentId;
        const QString agentName = agent ? agent->name() : choice.agentId;
        QString text = world.isEmpty()
                           ? tr("The current setup: %1 with %2").arg(environmentName, agentName)
                           : tr("The current setup: %1 (%2) with %3").arg(environmentName, world, agentName);
        if (choice.world) text += tr(" (the world as saved, without the unsaved edits)");
        experimentDialog_->setSetup(base, text);
    };
    useWindowSetup();
    connect(experimentDialog_, &ExperimentDialog::currentSetupRequested, this, useWindowSetup);
    // The dialog's progress, in the status bar too: a closed dialog's experiment runs on, and the class sees it.
    experimentIndicator_ = new QToolButton(this);
    experimentIndicator_->setObjectName(QStringLiteral("experimentIndicator"));
    experimentIndicator_->setAutoRaise(true);
    experimentIndicator_->setToolTip(tr("An experiment runs in the background: click to show it"));
    experimentIndicator_->hide();
    statusBar()->addPermanentWidget(experimentIndicator_);
    connect(experimentIndicator_, &QToolButton::clicked, this, [this] {
        experimentDialog_->show();
        experimentDialog_->raise();
        experimentDialog_->activateWindow();
    });
    QProgressBar* progress = experimentDialog_->progressBar();
    // Each ended run moves the bar; a start (whose bar may stay at 0) is seen by a look four times a second.
    connect(progress, &QProgressBar::valueChanged, this, &MainWindow::showExperimentProgress);
    auto* look = new QTimer(this);
    connect(look, &QTimer::timeout, this, &MainWindow::showExperimentProgress);
    look->start(250);
    connect(experimentDialog_, &ExperimentDialog::experimentFinished, this, &MainWindow::showExperimentProgress);
    return experimentDialog_;
}

void MainWindow::showExperimentProgress() {
    if (!experimentDialog_ || !experimentIndicator_) return;
    const QProgressBar* progress = experimentDialog_->progressBar();
    const bool running = experimentDialog_->isRunning();
    const int percent = progress->maximum() > 0 ? 100 * progress->value() / progress->maximum() : 0;
    experimentIndicator_->setText(tr("Experiment: %1 of %2 runs (%3 %)")
                                      .arg(QLocale().toString(progress->value()),
                                           QLocale().toString(progress->maximum()), QLocale().toString(percent)));
    experimentIndicator_->setVisible(running);
}

}  // namespace crawlerlab::gui

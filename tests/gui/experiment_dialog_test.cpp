// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
//
// Run → Experiment… runs a small sweep on a worker thread to the end, or is cancelled, while the
// GUI's event loop goes on (a QTimer keeps ticking), then shows the band chart and the summary table.
#include "app/gui/reports/experiment_dialog.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include "gui_test_support.h"

namespace crawlerlab::gui::testing {

namespace {
// Counts the ticks of a 5 ms timer on the GUI thread: the event loop's pulse during a run.
struct Pulse {
    Pulse() {
        QObject::connect(&timer, &QTimer::timeout, [this] { ++ticks; });
        timer.start(5);
    }
    QTimer timer;
    int ticks = 0;
};
}  // namespace

TEST_F(GuiTest, ExperimentDialogRunsASweepWithoutBlockingTheWindow) {
    ExperimentDialog& dialog = *window->experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8, 0.95"), 3, 200);
    QString error;
    const std::optional<ExperimentSpec> spec = dialog.spec(&error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->runCount(), 6);
    EXPECT_EQ(spec->environment, session->choice().environmentId);
    dialog.show();
    Pulse pulse;
    ASSERT_TRUE(dialog.start());
    EXPECT_TRUE(dialog.isRunning());
    // start() returns at once; the runs go on a worker thread while this thread turns its event loop.
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 60000));
    EXPECT_GT(pulse.ticks, 0);
    ASSERT_TRUE(dialog.results());
    const ExperimentResults& results = *dialog.results();
    EXPECT_FALSE(results.cancelled);
    ASSERT_EQ(results.runs.size(), 6u);
    for (const RunResult& run : results.runs) {
        EXPECT_TRUE(run.failure.isEmpty()) << run.failure.toStdString();
        EXPECT_EQ(run.log.steps(), 200);
    }
    EXPECT_EQ(dialog.progressBar()->value(), 6);
    EXPECT_EQ(dialog.progressBar()->maximum(), 6);
    ASSERT_EQ(dialog.summaryTable()->rowCount(), 2);
    EXPECT_TRUE(dialog.summaryTable()->item(0, 0)->text().contains(QStringLiteral("0.8")));
    EXPECT_EQ(dialog.summaryTable()->item(1, 1)->text(), QStringLiteral("3"));
    ASSERT_TRUE(dialog.chartView()->chart());
    EXPECT_GE(dialog.chartView()->chart()->series().size(), 4);  // a band and a mean per value

    // Export results…: crawlerlab-cli experiment's files.
    QTemporaryDir dir;
    ASSERT_TRUE(dialog.exportResults(dir.path(), &error)) << error.toStdString();
    for (const char* name : {"steps.csv", "episodes.csv", "cycles.csv", "curves.csv", "summary.csv", "summary.json",
                             "learning-curve.png", "gait-curve.svg", "summary.pdf"})
        EXPECT_TRUE(QFileInfo(dir.filePath(QString::fromLatin1(name))).size() > 0) << name;
    // One policy per value (JSON and CSV), as the CLI writes them.
    EXPECT_EQ(QDir(dir.filePath(QStringLiteral("policies"))).entryList(QDir::Files).size(), 2 * 2);
    QFile steps(dir.filePath(QStringLiteral("steps.csv")));
    ASSERT_TRUE(steps.open(QIODevice::ReadOnly));
    EXPECT_EQ(steps.readAll().trimmed().split('\n').size(), 1 + 6 * 200);
}

// After the last run the bands and the summary over all their steps are still to compute (half a minute for 50
// runs of 3 M steps): the dialog says so at once, and Cancel, with nothing left to stop, is off. The two final
// figures' columns say what each measures.
TEST_F(GuiTest, ExperimentDialogSaysItComputesTheSummaryAndWhatEachColumnMeasures) {
    ExperimentDialog& dialog = *window->experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.5, 0.95"), 2, 300);
    auto* cancel = dialog.findChild<QPushButton*>(QStringLiteral("cancelExperiment"));
    ASSERT_NE(cancel, nullptr);
    QString statusAtLastRun;
    bool cancelAtLastRun = true;
    QObject::connect(dialog.progressBar(), &QProgressBar::valueChanged, &dialog, [&](int value) {
        if (value != dialog.progressBar()->maximum() || value == 0) return;
        statusAtLastRun = dialog.statusLabel()->text();
        cancelAtLastRun = cancel->isEnabled();
    });
    dialog.show();
    ASSERT_TRUE(dialog.start());
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 60000));
    EXPECT_EQ(statusAtLastRun.toStdString(), "All 4 runs done: computing the chart and the summary…");
    EXPECT_FALSE(cancelAtLastRun);
    EXPECT_TRUE(dialog.statusLabel()->text().startsWith("Done: 4 runs")) << dialog.statusLabel()->text().toStdString();
    QTableWidget* table = dialog.summaryTable();
    EXPECT_EQ(table->horizontalHeaderItem(4)->text().toStdString(), "Greedy gait from the start (95 % CI)");
    EXPECT_EQ(table->horizontalHeaderItem(5)->text().toStdString(), "Reward while learning (last 50 steps)");
    EXPECT_TRUE(table->horizontalHeaderItem(4)->toolTip().contains("greedy policy walks from the world's start"));
    EXPECT_TRUE(table->horizontalHeaderItem(5)->toolTip().contains("exploring agent got over its last 50 steps"));
    // The cells are the summary's two figures: the greedy cycle's and the moving average's.
    const ValueSummary& half = dialog.results()->values.at(0);
    EXPECT_TRUE(table->item(0, 4)->text().startsWith(QString::number(half.finalMean, 'f', 3)));
    EXPECT_EQ(table->item(0, 5)->text(), QString::number(half.finalMovingMean, 'f', 3));
}

TEST_F(GuiTest, ExperimentDialogCanBeCancelled) {
    ExperimentDialog& dialog = *window->experimentDialog();
    // Long enough that it cannot end by itself before the cancel.
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8, 0.95"), 3, 5000000);
    Pulse pulse;
    ASSERT_TRUE(dialog.start());
    processFor(100);
    EXPECT_TRUE(dialog.isRunning());
    dialog.cancel();
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 30000));
    // The window's loop turned while the runs went on (a count, not a rate: a loaded machine gave 5 ticks of the
    // 5 ms timer in 100 ms, and the old "more than 5" failed there).
    EXPECT_GT(pulse.ticks, 0);
    ASSERT_TRUE(dialog.results());
    EXPECT_TRUE(dialog.results()->cancelled);
    // The dialog can run again after a cancel.
    dialog.setSweep(QStringLiteral("epsilon"), QStringLiteral("0, 0.1"), 3, 200);
    ASSERT_TRUE(dialog.start());
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 60000));
    ASSERT_TRUE(dialog.results());
    EXPECT_FALSE(dialog.results()->cancelled);
}

TEST_F(GuiTest, ExperimentDialogOpensTheShippedFilesAndRejectsBadValues) {
    ExperimentDialog& dialog = *window->experimentDialog();
    ASSERT_TRUE(dialog.loadFile(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/experiments/gamma.experiment.json")));
    QString error;
    std::optional<ExperimentSpec> spec = dialog.spec(&error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->sweepKey, QStringLiteral("gamma"));
    EXPECT_EQ(spec->sweepValues.size(), 5);
    EXPECT_EQ(spec->seeds.size(), 30u);
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.9, high"), 2, 100);
    EXPECT_FALSE(dialog.spec(&error));
    EXPECT_TRUE(error.contains(QStringLiteral("high")));
    EXPECT_FALSE(dialog.loadFile(QStringLiteral("/nonexistent.experiment.json")));
}

TEST_F(GuiTest, ExperimentDialogKeepsAFilesEnvironmentSweep) {
    // The form cannot type whole environments as a comma list: the file's sweep is kept as it is.
    ExperimentDialog& dialog = *window->experimentDialog();
    ASSERT_TRUE(dialog.loadFile(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/experiments/models.experiment.json")));
    QString error;
    std::optional<ExperimentSpec> spec = dialog.spec(&error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->sweepKey, QStringLiteral("environment"));
    ASSERT_EQ(spec->sweepEnvironments.size(), 2u);
    EXPECT_EQ(spec->environmentFor(1), QStringLiteral("crawler"));
    auto* values = dialog.findChild<QLineEdit*>(QStringLiteral("sweepValues"));
    ASSERT_TRUE(values);
    EXPECT_TRUE(values->isReadOnly());
    EXPECT_EQ(values->text(), QStringLiteral("reward-table, kinematic"));
    // Choosing γ instead sweeps γ on the file's base environment.
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.9, 0.95"), 2, 100);
    EXPECT_FALSE(values->isReadOnly());
    spec = dialog.spec(&error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->sweepKey, QStringLiteral("gamma"));
    EXPECT_TRUE(spec->sweepEnvironments.empty());
    EXPECT_FALSE(spec->sweepsEnvironment());
    EXPECT_EQ(spec->environmentFor(1), QStringLiteral("crawler-table"));
    // A file without an environment sweep no longer offers it.
    ASSERT_TRUE(dialog.loadFile(QStringLiteral(CRAWLERLAB_SOURCE_DIR "/experiments/gamma.experiment.json")));
    for (const QComboBox* box : dialog.findChildren<QComboBox*>())
        EXPECT_LT(box->findData(QStringLiteral("environment")), 0);
    spec = dialog.spec(&error);
    ASSERT_TRUE(spec) << error.toStdString();
    EXPECT_EQ(spec->sweepKey, QStringLiteral("gamma"));
    EXPECT_FALSE(values->isReadOnly());
}

TEST_F(GuiTest, RunMenuOpensTheExperimentDialogAndFileMenuHasTheExports) {
    QAction* experiment = nullptr;
    QStringList exports;
    for (QAction* menu : window->menuBar()->actions()) {
        if (!menu->menu()) continue;
        for (QAction* action : menu->menu()->actions()) {
            if (action->text() == QStringLiteral("&Experiment…")) experiment = action;
            if (action->menu() && action->text() == QStringLiteral("&Export…"))
                for (QAction* item : action->menu()->actions())
                    if (!item->isSeparator()) exports.append(item->text());
        }
    }
    ASSERT_TRUE(experiment);
    experiment->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(window->experimentDialog()->isVisible());
    EXPECT_EQ(exports.size(), 4) << exports.join(QStringLiteral(", ")).toStdString();
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

namespace {
// Clicks the button of the next modal question whose text (without its "&") is `text`; records the question.
void answerWith(const QString& text, QString* asked) {
    QTimer::singleShot(50, [text, asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        *asked = box->objectName();
        for (QAbstractButton* button : box->buttons())
            if (QString(button->text()).remove(QLatin1Char('&')) == text) return button->click();
        box->reject();
    });
}
}  // namespace

// Cancel before the first run ended: no axes over nothing, no table of zeros, and nothing exported (the runs
// under way had written a 119 MB steps.csv beside a summary of 0 runs).
TEST_F(GuiTest, ACancelBeforeAnyRunEndedShowsAndExportsNothing) {
    ExperimentDialog& dialog = *window->experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8, 0.95"), 2, 50000000);
    ASSERT_TRUE(dialog.start());
    processFor(100);
    dialog.cancel();
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 30000));
    ASSERT_TRUE(dialog.results());
    EXPECT_EQ(dialog.endedRuns(), 0);
    EXPECT_EQ(dialog.summaryTable()->rowCount(), 0);
    ASSERT_TRUE(dialog.chartView()->chart());
    EXPECT_TRUE(dialog.chartView()->chart()->series().isEmpty());
    EXPECT_TRUE(dialog.statusLabel()->text().contains(QStringLiteral("nothing to show or export")))
        << dialog.statusLabel()->text().toStdString();
    auto* exportButton = dialog.findChild<QPushButton*>();
    for (QPushButton* button : dialog.findChildren<QPushButton*>())
        if (button->text().contains(QStringLiteral("Export"))) exportButton = button;
    ASSERT_NE(exportButton, nullptr);
    EXPECT_FALSE(exportButton->isEnabled());
    QTemporaryDir dir;
    QString error;
    EXPECT_FALSE(dialog.exportResults(dir.path(), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("cancelled before any run ended"))) << error.toStdString();
    EXPECT_TRUE(QDir(dir.path()).isEmpty()) << "files were written";
}

// An export goes into an empty or new folder, never into one an earlier export (or anything else) fills, and
// never into the working folder for want of a name.
TEST_F(GuiTest, AnExportRefusesAFolderThatHoldsFilesAndAnUnnamedOne) {
    ExperimentDialog& dialog = *window->experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8"), 1, 100);
    ASSERT_TRUE(dialog.start());
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 60000));
    QTemporaryDir dir;
    QString error;
    ASSERT_TRUE(dialog.exportResults(dir.filePath(QStringLiteral("first")), &error)) << error.toStdString();
    const QDateTime written = QFileInfo(dir.filePath(QStringLiteral("first/summary.csv"))).lastModified();
    EXPECT_FALSE(dialog.exportResults(dir.filePath(QStringLiteral("first")), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("already holds files"))) << error.toStdString();
    EXPECT_EQ(QFileInfo(dir.filePath(QStringLiteral("first/summary.csv"))).lastModified(), written);
    EXPECT_FALSE(dialog.exportResults(QString(), &error));
    EXPECT_EQ(error.toStdString(), "Choose a folder to export into");
    EXPECT_FALSE(dialog.exportResults(QStringLiteral("  "), &error));
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("empty")));
    EXPECT_TRUE(dialog.exportResults(dir.filePath(QStringLiteral("empty")), &error)) << error.toStdString();
}

// Quitting while an experiment runs in the background (its dialog closed) asks first; "Keep running" keeps the
// window and the experiment.
TEST_F(GuiTest, QuittingDuringABackgroundExperimentAsksFirst) {
    ExperimentDialog& dialog = *window->experimentDialog();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8, 0.95"), 2, 50000000);
    ASSERT_TRUE(dialog.start());
    dialog.close();
    QString asked;
    answerWith(QStringLiteral("Keep running"), &asked);
    EXPECT_FALSE(window->close());
    EXPECT_EQ(asked.toStdString(), "runningExperimentPrompt");
    EXPECT_TRUE(dialog.isRunning());
    asked.clear();
    answerWith(QStringLiteral("Quit anyway"), &asked);
    EXPECT_TRUE(window->close());
    EXPECT_EQ(asked.toStdString(), "runningExperimentPrompt");
    dialog.cancel();
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 30000));
}

}  // namespace crawlerlab::gui::testing

namespace crawlerlab::gui::testing {

// An experiment whose dialog was closed runs on: the status bar says so with its progress, and a click on it
// brings the dialog back.
TEST_F(GuiTest, TheStatusBarShowsABackgroundExperimentAndAClickRaisesItsDialog) {
    ExperimentDialog& dialog = *window->experimentDialog();
    QToolButton* indicator = window->experimentIndicator();
    ASSERT_TRUE(indicator);
    EXPECT_FALSE(indicator->isVisible());
    dialog.show();
    dialog.setSweep(QStringLiteral("gamma"), QStringLiteral("0.8, 0.95"), 2, 5000000);
    ASSERT_TRUE(dialog.start());
    QTest::keyClick(&dialog, Qt::Key_Escape);  // closes the dialog; the runs go on
    ASSERT_TRUE(processUntil([&] { return !dialog.isVisible(); }, 2000));
    ASSERT_TRUE(dialog.isRunning());
    EXPECT_TRUE(processUntil([&] { return indicator->isVisible(); }, 2000));
    EXPECT_TRUE(indicator->text().startsWith(QStringLiteral("Experiment: 0 of 4 runs")))
        << indicator->text().toStdString();
    QTest::mouseClick(indicator, Qt::LeftButton);
    EXPECT_TRUE(dialog.isVisible());
    dialog.cancel();
    ASSERT_TRUE(processUntil([&] { return !dialog.isRunning(); }, 30000));
    EXPECT_FALSE(indicator->isVisible());
}

}  // namespace crawlerlab::gui::testing

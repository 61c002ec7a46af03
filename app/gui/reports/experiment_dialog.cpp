// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/reports/experiment_dialog.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "app/charts/experiment_charts.h"
#include "app/charts/experiment_report.h"
#include "app/gui/reports/experiment_job.h"

namespace crawlerlab::gui {

namespace {
QString number(double value, int digits = 3) {
    return QLocale().toString(value, 'f', digits);
}
}  // namespace

ExperimentDialog::ExperimentDialog(const PluginRegistry& registry, QWidget* parent)
    : QDialog(parent), registry_(registry), job_(std::make_unique<ExperimentJob>(registry)) {
    setWindowTitle(tr("Experiment"));
    source_ = new QLabel(this);
    source_->setWordWrap(true);
    auto* open = new QPushButton(tr("Open experiment file…"), this);
    auto* current = new QPushButton(tr("Use the window's setup"), this);
    key_ = new QComboBox(this);
    key_->addItem(tr("γ (gamma)"), QStringLiteral("gamma"));
    key_->addItem(tr("ε (epsilon)"), QStringLiteral("epsilon"));
    key_->addItem(tr("α (alpha)"), QStringLiteral("alpha"));
    key_->addItem(tr("algorithm (plugin ids)"), QStringLiteral("algorithm"));
    key_->addItem(tr("nothing (seeds only)"), QString());
    values_ = new QLineEdit(QStringLiteral("0.5, 0.8, 0.9, 0.95, 0.99"), this);
    values_->setObjectName(QStringLiteral("sweepValues"));
    values_->setToolTip(tr("A comma-separated list: numbers, or plugin ids when the algorithm is swept"));
    seeds_ = new QSpinBox(this);
    seeds_->setRange(1, 1000);
    seeds_->setValue(10);
    steps_ = new QSpinBox(this);
    steps_->setRange(10, 10000000);
    steps_->setSingleStep(1000);
    steps_->setValue(2000);
    auto* form = new QFormLayout();
    form->addRow(tr("Setup"), source_);
    auto* sources = new QHBoxLayout();
    sources->addWidget(open);
    sources->addWidget(current);
    form->addRow(QString(), sources);
    form->addRow(tr("Sweep"), key_);
    form->addRow(tr("Values"), values_);
    form->addRow(tr("Seeds"), seeds_);
    form->addRow(tr("Steps per run"), steps_);

    run_ = new QPushButton(tr("&Run"), this);
    cancel_ = new QPushButton(tr("&Cancel"), this);
    cancel_->setObjectName(QStringLiteral("cancelExperiment"));
    export_ = new QPushButton(tr("&Export results…"), this);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    status_ = new QLabel(this);
    auto* buttons = new QHBoxLayout();
    buttons->addWidget(progress_, 1);
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addWidget(export_);

    chartView_ = new QChartView(this);
    chartView_->setRenderHint(QPainter::Antialiasing);
    chartView_->setMinimumHeight(260);
    table_ = new QTableWidget(0, 6, this);
    labelColumns(50);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(chartView_);
    splitter->addWidget(table_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(status_);
    layout->addWidget(splitter, 1);
    resize(900, 760);

    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open experiment"), QString(),
                                                          tr("Experiments (*.experiment.json);;All files (*)"));
        if (!path.isEmpty()) loadFile(path);
    });
    connect(current, &QPushButton::clicked, this, &ExperimentDialog::currentSetupRequested);
    connect(key_, &QComboBox::currentIndexChanged, this,
            [this] { values_->setReadOnly(key_->currentData().toString().startsWith(QLatin1String("environment"))); });
    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &ExperimentDialog::cancel);
    connect(export_, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the results into"));
        QString error;
        if (!dir.isEmpty() && !exportResults(dir, &error)) showError(error);
    });
    connect(job_.get(), &ExperimentJob::progressed, this, [this](int done, int total) {
        // The last run's end is not the experiment's: the bands and the summary over every step of every run
        // are computed after it (seconds for millions of steps), and Cancel has nothing left to stop then.
        if (done == total) {
            status_->setText(tr("All %1 runs done: computing the chart and the summary…").arg(total));
            cancel_->setEnabled(false);
        } else {
            status_->setText(tr("%1 of %2 runs done").arg(done).arg(total));
        }
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(job_.get(), &ExperimentJob::finished, this, &ExperimentDialog::onFinished);
    updateButtons();
}

// The job (cancelled and joined) goes before the widgets; the view owns its chart.
ExperimentDialog::~ExperimentDialog() = default;

void ExperimentDialog::setSetup(const ExperimentSpec& base, const QString& source) {
    base_ = base;
    source_->setText(source);
    // An environment sweep cannot be typed as a comma list: it is offered as the file has it, read-only.
    for (int i = key_->count(); i-- > 0;)
        if (key_->itemData(i).toString().startsWith(QLatin1String("environment"))) key_->removeItem(i);
    if (base.sweepsEnvironment()) key_->insertItem(0, tr("%1 (as in the file)").arg(base.sweepKey), base.sweepKey);
    const int index = key_->findData(base.sweepKey);
    if (index >= 0) key_->setCurrentIndex(index);
    QStringList values;
    for (int v = 0; v < base.sweepValues.size(); ++v) values.append(base.valueLabel(v));
    if (!values.isEmpty()) values_->setText(values.join(QStringLiteral(", ")));
    values_->setReadOnly(base.sweepsEnvironment());
    if (!base.seeds.empty()) seeds_->setValue(static_cast<int>(base.seeds.size()));
    if (base.steps > 0) steps_->setValue(static_cast<int>(std::min<long long>(base.steps, steps_->maximum())));
    steps_->setEnabled(base.episodes == 0);
}

bool ExperimentDialog::loadFile(const QString& path) {
    QString error;
    const std::optional<ExperimentSpec> spec = loadExperiment(path, &error);
    if (!spec) {
        showError(error);
        return false;
    }
    setSetup(*spec, tr("%1: %2").arg(QFileInfo(path).fileName(), spec->description));
    return true;
}

void ExperimentDialog::setSweep(const QString& key, const QString& values, int seeds, long long steps) {
    key_->setCurrentIndex(std::max(0, key_->findData(key)));
    values_->setText(values);
    seeds_->setValue(seeds);
    steps_->setValue(static_cast<int>(steps));
}

std::optional<ExperimentSpec> ExperimentDialog::spec(QString* error) const {
    ExperimentSpec spec = base_;
    spec.sweepKey = key_->currentData().toString();
    const bool fileSweep = base_.sweepsEnvironment() && spec.sweepKey == base_.sweepKey;
    if (!fileSweep) {
        spec.sweepValues.clear();
        spec.sweepEnvironments.clear();
        spec.sweepLabels.clear();
    }
    if (!spec.sweepKey.isEmpty() && !fileSweep) {
        for (const QString& part : values_->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const QString text = part.trimmed();
            bool ok = true;
            const double d = text.toDouble(&ok);
            if (spec.sweepKey == QLatin1String("algorithm")) {
                spec.sweepValues.append(text);
            } else if (ok) {
                spec.sweepValues.append(d);
            } else {
                if (error) *error = tr("Values: \"%1\" is not a number").arg(text);
                return std::nullopt;
            }
        }
        if (spec.sweepValues.isEmpty()) {
            if (error) *error = tr("Values: give at least one value, separated by commas");
            return std::nullopt;
        }
    }
    // The file's own seeds when their number is kept, else 1..N.
    if (static_cast<int>(spec.seeds.size()) != seeds_->value()) {
        spec.seeds.clear();
        for (int s = 1; s <= seeds_->value(); ++s) spec.seeds.push_back(static_cast<uint32_t>(s));
    }
    if (spec.episodes == 0) spec.steps = steps_->value();
    return spec;
}

bool ExperimentDialog::start(int threads) {
    QString error;
    const std::optional<ExperimentSpec> s = spec(&error);
    if (!s || !job_->start(*s, threads, &error)) {
        showError(error);
        return false;
    }
    progress_->setRange(0, s->runCount());
    progress_->setValue(0);
    status_->setText(tr("Running %1 runs on the machine's cores…").arg(s->runCount()));
    updateButtons();
    return true;
}

void ExperimentDialog::cancel() {
    if (!job_->isRunning()) return;
    job_->cancel();
    status_->setText(tr("Cancelling after the runs under way…"));
}

bool ExperimentDialog::isRunning() const {
    return job_->isRunning();
}

const std::optional<ExperimentResults>& ExperimentDialog::results() const {
    return job_->results();
}

void ExperimentDialog::onFinished() {
    updateButtons();
    if (!job_->results()) {
        showError(job_->error());
    } else {
        const ExperimentResults& r = *job_->results();
        if (endedRuns() == 0) {
            // Cancelled before the first run ended: axes over nothing and a table of zeros would read as results.
            QChart* old = chartView_->chart();
            chartView_->setChart(new QChart);
            delete old;
            table_->setRowCount(0);
            status_->setText(tr("Cancelled before any run ended: nothing to show or export"));
        } else {
            showResults(r);
            status_->setText(r.cancelled
                                 ? tr("Cancelled: the chart and the table show the %1 runs that ended").arg(endedRuns())
                                 : tr("Done: %1 runs in %2 s").arg(r.runs.size()).arg(number(r.seconds, 1)));
        }
    }
    emit experimentFinished();
}

void ExperimentDialog::labelColumns(int window) {
    // The two "final" figures measure different things, and differ when the greedy policy has more than one
    // cycle: the greedy gait is the cycle the policy walks from the world's start state, the reward while learning
    // is what the exploring agent got where it was (the chart's curve), possibly in a better cycle elsewhere.
    const QStringList headers = {tr("Value"),
                                 tr("Runs"),
                                 tr("Median steps to the optimal gait"),
                                 tr("Reached it"),
                                 tr("Greedy gait from the start (95 % CI)"),
                                 tr("Reward while learning (last %1 steps)").arg(window)};
    const QStringList tips = {
        QString(),
        tr("The seeds that ran to the end"),
        tr("The optimal gait is the best cycle a planner with this value finds on the world (value iteration on its "
           "model); the median is over the runs whose greedy gait settled on it"),
        tr("The share of the runs whose greedy gait settled on the optimal gait"),
        tr("Reward per step of the cycle the greedy policy walks from the world's start state after the last step, "
           "with the world's rewards: mean and 95 % confidence interval over the seeds"),
        tr("Mean reward per step the exploring agent got over its last %1 steps (the chart's curve at its end), over "
           "the seeds. It exceeds the greedy gait when exploration took the agent into a better cycle than the one "
           "the greedy policy reaches from the start")
            .arg(window)};
    table_->setHorizontalHeaderLabels(headers);
    for (int c = 0; c < tips.size(); ++c) table_->horizontalHeaderItem(c)->setToolTip(tips[c]);
}

void ExperimentDialog::showResults(const ExperimentResults& results) {
    labelColumns(results.spec.window);
    QChart* old = chartView_->chart();
    chartView_->setChart(charts::learningCurveChart(results, charts::Curve::MovingAverage));
    delete old;
    table_->setRowCount(static_cast<int>(results.values.size()));
    for (int v = 0; v < static_cast<int>(results.values.size()); ++v) {
        const ValueSummary& s = results.values[v];
        const QStringList cells = {
            charts::valueName(results.spec, v),
            QString::number(s.runs),
            s.medianStepsToOptimal < 0 ? tr("not reached") : QString::number(s.medianStepsToOptimal, 'f', 0),
            tr("%1 %").arg(number(100 * s.reachedShare, 0)),
            tr("%1 (%2 – %3)").arg(number(s.finalMean), number(s.finalLower), number(s.finalUpper)),
            number(s.finalMovingMean)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 0) item->setForeground(charts::seriesColour(v));
            table_->setItem(v, c, item);
        }
    }
}

int ExperimentDialog::endedRuns() const {
    if (!results()) return 0;
    int ended = 0;
    for (const ValueSummary& value : results()->values) ended += value.runs;
    return ended;
}

bool ExperimentDialog::exportResults(const QString& directory, QString* error) {
    const auto refuse = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!results()) return refuse(tr("Run an experiment first"));
    if (endedRuns() == 0) return refuse(tr("Nothing to export: the experiment was cancelled before any run ended"));
    // An empty name would be the working folder, wherever the program was started.
    if (directory.trimmed().isEmpty()) return refuse(tr("Choose a folder to export into"));
    const QDir folder(directory);
    const QStringList held = folder.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
    if (!held.isEmpty())
        return refuse(tr("%1 already holds files (%2): choose an empty folder or make a new one, so that an "
                         "earlier export is neither overwritten nor mixed with this one")
                          .arg(QDir::toNativeSeparators(folder.absolutePath()),
                               held.size() > 3 ? held.mid(0, 3).join(QStringLiteral(", ")) + QStringLiteral(", …")
                                               : held.join(QStringLiteral(", "))));
    // The files crawlerlab-cli experiment writes, under the same names, at its default chart size.
    if (!writeExperimentReport(*results(), registry_, directory, QSize(1000, 600), error)) return false;
    status_->setText(tr("Exported to %1").arg(directory));
    return true;
}

void ExperimentDialog::showError(const QString& message) {
    status_->setText(tr("<span style='color:#b00020'>%1</span>").arg(message.toHtmlEscaped()));
}

void ExperimentDialog::updateButtons() {
    const bool running = job_->isRunning();
    run_->setEnabled(!running);
    cancel_->setEnabled(running);
    export_->setEnabled(!running && endedRuns() > 0);
}

}  // namespace crawlerlab::gui

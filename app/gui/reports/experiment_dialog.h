// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// Run → Experiment…: one setup over N seeds, sweeping one parameter over a list of values, run on the machine's
// cores by an ExperimentJob while the window goes on; then the mean ± 95 % band of the reward per value and the
// summary table (median steps to the optimal gait, final average reward). The setup is the window's current one
// or an *.experiment.json file; the form's sweep, seeds and steps apply to either.
#include <QDialog>
#include <memory>
#include <optional>

#include "app/experiment/experiment_results.h"

class QChartView;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace crawlerlab {
class PluginRegistry;
}

namespace crawlerlab::gui {

class ExperimentJob;

class ExperimentDialog : public QDialog {
    Q_OBJECT

public:
    ExperimentDialog(const PluginRegistry& registry, QWidget* parent = nullptr);
    ~ExperimentDialog() override;

    /** The setup the sweep is applied to (environment, algorithm and their parameters); fills the form. */
    void setSetup(const ExperimentSpec& base, const QString& source);
    /** Opens an experiment file as the setup; its error is shown and returned as false. */
    bool loadFile(const QString& path);
    /** Sets the form: swept `key` (empty for none) over the comma list `values`, `seeds` seeds, `steps` steps. */
    void setSweep(const QString& key, const QString& values, int seeds, long long steps);
    /** The experiment the form describes; nothing and `error` when a value does not parse. */
    std::optional<ExperimentSpec> spec(QString* error) const;

    /** Starts the experiment in the background; false with the error shown when it cannot. */
    bool start(int threads = 0);
    void cancel();
    bool isRunning() const;
    /** The last finished experiment's results (a cancelled one's too). */
    const std::optional<ExperimentResults>& results() const;

    /**
     * The results' files, the same as `crawlerlab-cli experiment` writes (writeExperimentReport()), into an empty
     * or new folder: an earlier export there would be overwritten in part and mixed with these. Refused, with
     * `error`, when no run ended (a cancel before the first) or the folder is unnamed or holds files.
     */
    bool exportResults(const QString& directory, QString* error);
    /** The runs of the last results that ended (a cancel leaves the ones under way unfinished). */
    int endedRuns() const;

    QProgressBar* progressBar() const { return progress_; }
    QTableWidget* summaryTable() const { return table_; }
    QChartView* chartView() const { return chartView_; }
    QLabel* statusLabel() const { return status_; }

signals:
    void experimentFinished();
    /** The "Use the window's setup" button: the window answers with setSetup(). */
    void currentSetupRequested();

private:
    void onFinished();
    /** The summary table's headers and their explanations; `window` is the moving average's, in steps. */
    void labelColumns(int window);
    void showResults(const ExperimentResults& results);
    void showError(const QString& message);
    void updateButtons();

    const PluginRegistry& registry_;
    std::unique_ptr<ExperimentJob> job_;
    ExperimentSpec base_;
    QLabel* source_ = nullptr;
    QComboBox* key_ = nullptr;
    QLineEdit* values_ = nullptr;
    QSpinBox* seeds_ = nullptr;
    QSpinBox* steps_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* export_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QChartView* chartView_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace crawlerlab::gui

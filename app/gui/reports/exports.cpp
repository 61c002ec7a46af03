// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "app/gui/reports/exports.h"

#include <QGuiApplication>
#include <QPainter>
#include <QScreen>
#include <cmath>

#include "app/experiment/experiment_export.h"
#include "app/export/picture_export.h"
#include "app/gui/run/learning_curves_panel.h"
#include "app/gui/run/value_table_view.h"
#include "app/gui/session/learning_session.h"
#include "sdk/runner/step_log_csv.h"

namespace crawlerlab::gui {

Exports::Exports(LearningSession& session, ValueTableView& valueTable, LearningCurvesPanel& curves, QObject* parent)
    : QObject(parent), session_(session), valueTable_(valueTable), curves_(curves) {}

bool Exports::report(bool ok, const QString& error, const QString& done) {
    if (!ok) {
        emit errorOccurred(error);
        return false;
    }
    emit statusMessage(done);
    return true;
}

QString Exports::valueTableTitle() const {
    const SessionChoice& choice = session_.choice();
    const World* model = session_.model();
    const AgentPlugin* agent = session_.registry().agentPlugin(choice.agentId);
    QStringList parts;
    const QString world = worldName_ ? worldName_() : QString();
    parts << (!world.isEmpty() ? world : model && !model->name.isEmpty() ? model->name : choice.environmentId);
    parts << (agent ? agent->name() : choice.agentId);
    const auto number = [&](const char* key, const QString& symbol) {
        const QVariant v = choice.agentParameters.value(QLatin1String(key));
        if (v.isValid()) parts << QStringLiteral("%1 %2").arg(symbol, QString::number(v.toDouble(), 'g', 4));
    };
    number("gamma", QStringLiteral("γ"));
    number("epsilon", QStringLiteral("ε"));
    parts << tr("step %1").arg(session_.runner().snapshot().steps + session_.earlierSteps());
    return parts.join(QStringLiteral(" · "));
}

bool Exports::exportValueTable(const QString& path) {
    QString error;
    if (!valueTable_.hasTable()) return report(false, tr("%1: the value table shows nothing yet").arg(path), QString());
    // Cropped to the table and its caption, cells as large as on screen; the PNG at twice the screen's pixel
    // ratio, so it stays sharp in a report; SVG and PDF are the same painting as vectors.
    const QString title = valueTableTitle();
    const double cell = std::fmax(valueTable_.shownCellSize(), 48);
    const QSize size = valueTable_.contentSize(cell, title).toSize();
    const QScreen* screen = valueTable_.screen() ? valueTable_.screen() : QGuiApplication::primaryScreen();
    const double ratio = 2 * (screen ? screen->devicePixelRatio() : 1.0);
    const bool ok = exportPicture(
        path, size,
        [this, title](QPainter& painter, const QRectF& target) {
            valueTable_.paintTable(painter, target.size(), title);
        },
        &error, title, ratio);
    return report(ok, error, tr("Value table exported to %1").arg(path));
}

bool Exports::exportCurves(const QString& base, const QString& suffix) {
    QString error;
    for (int c = 0; c < LearningCurvesPanel::ChartCount; ++c) {
        const auto chart = static_cast<LearningCurvesPanel::Chart>(c);
        const QString path = QStringLiteral("%1-%2.%3").arg(base, LearningCurvesPanel::chartKey(chart), suffix);
        if (!curves_.exportChart(chart, path, &error)) return report(false, error, QString());
    }
    return report(true, error, tr("Learning curves exported to %1-*.%2").arg(base, suffix));
}

bool Exports::exportMetricsCsv(const QString& path) {
    QString error;
    const MetricLog log = session_.runner().metrics();
    QString episodes = path;
    if (episodes.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) episodes.chop(4);
    episodes += QStringLiteral("-episodes.csv");
    StepLogCsv steps(LogRows::Steps), episodeRows(LogRows::Episodes);
    steps.add(log, session_.cols());
    episodeRows.add(log, session_.cols());
    const bool ok = steps.save(path, &error) && episodeRows.save(episodes, &error);
    return report(ok, error, tr("Metrics exported to %1 and %2").arg(path, episodes));
}

bool Exports::exportPolicy(const QString& path) {
    const World* model = session_.model();
    if (!model) return report(false, tr("%1: this environment has no grid model to export").arg(path), {});
    const AgentSnapshot agent = session_.runner().snapshot().agent;
    QString error;
    const bool ok = path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)
                        ? writeSnapshotCsv(*model, agent, path, &error)
                        : writeSnapshotJson(*model, agent, path, &error);
    return report(ok, error, tr("Policy, V and Q exported to %1").arg(path));
}

}  // namespace crawlerlab::gui

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "sdk/runner/step_log_csv.h"

#include <QTextStream>
#include <algorithm>

#include "sdk/atomic_save.h"
#include "sdk/number_text.h"

namespace crawlerlab {

namespace {
const char kStepColumns[] = "step,row,col,action,reward,cumulative_reward,moving_average,epsilon,residual";
const char kEpisodeColumns[] = "episode,end_step,length,return";
void writeStep(QTextStream& out, const QString& leading, const StepMetrics& r, int cols) {
    const int width = std::max(1, cols);
    out << leading << r.step << ',' << r.state / width << ',' << r.state % width << ',' << core::actionName(r.action)
        << ',' << shortestText(r.reward) << ',' << shortestText(r.cumulative) << ',' << shortestText(r.movingAverage)
        << ',' << shortestText(r.epsilon) << ',' << shortestText(r.residual) << '\n';
}
}  // namespace

QString csvField(const QString& text) {
    const bool plain = std::none_of(text.begin(), text.end(), [](QChar c) {
        return c == QLatin1Char(',') || c == QLatin1Char('"') || c == QLatin1Char('\r') || c == QLatin1Char('\n');
    });
    if (plain) return text;
    return QLatin1Char('"') + QString(text).replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
}

QString csvLine(const QStringList& fields) {
    QStringList quoted;
    for (const QString& f : fields) quoted << csvField(f);
    return quoted.join(QLatin1Char(','));
}

StepLogCsv::StepLogCsv(LogRows rows, const QStringList& leadingColumns) : rows_(rows) {
    if (!leadingColumns.isEmpty()) text_ += csvLine(leadingColumns).toUtf8() + ',';
    text_ += rows == LogRows::Steps ? kStepColumns : kEpisodeColumns;
    text_ += '\n';
}

void StepLogCsv::add(const MetricLog& log, int cols, const QStringList& leadingFields) {
    const QString leading = leadingFields.isEmpty() ? QString() : csvLine(leadingFields) + QLatin1Char(',');
    QTextStream out(&text_, QIODevice::WriteOnly | QIODevice::Append);
    if (rows_ == LogRows::Episodes) {
        for (const EpisodeMetrics& e : log.episodes())
            out << leading << e.episode << ',' << e.endStep << ',' << e.length << ',' << shortestText(e.episodeReturn)
                << '\n';
        return;
    }
    log.forEachStep([&](const StepMetrics& r) { writeStep(out, leading, r, cols); });
}

void StepLogCsv::addSteps(const std::vector<StepMetrics>& rows, int cols) {
    QTextStream out(&text_, QIODevice::WriteOnly | QIODevice::Append);
    for (const StepMetrics& r : rows) writeStep(out, QString(), r, cols);
}

QByteArray StepLogCsv::takeText() {
    QByteArray taken;
    taken.swap(text_);
    return taken;
}

bool StepLogCsv::save(const QString& path, QString* error) const {
    QString reason;
    if (writeFileAtomically(path, text_, &reason)) return true;
    if (error) *error = path + QStringLiteral(": ") + reason;
    return false;
}

}  // namespace crawlerlab

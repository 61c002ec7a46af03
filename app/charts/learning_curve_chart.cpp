// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QAreaSeries>
#include <QChart>
#include <QCoreApplication>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QValueAxis>
#include <algorithm>

#include "experiment_charts.h"

namespace crawlerlab::charts {

namespace {

// A class for lupdate to see the context of the tr() calls below (a free tr() would be "crawlerlab::charts").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(crawlerlab::charts)
};

// Colour-blind-safe (Okabe-Ito), then a few more: a sweep rarely has more than eight values.
const QColor kPalette[] = {QColor(0, 114, 178),  QColor(213, 94, 0),   QColor(0, 158, 115), QColor(204, 121, 167),
                           QColor(230, 159, 0),  QColor(86, 180, 233), QColor(0, 0, 0),     QColor(120, 80, 40),
                           QColor(150, 150, 30), QColor(90, 90, 200)};

}  // namespace

QColor seriesColour(int index) {
    return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

QString valueName(const ExperimentSpec& spec, int index) {
    static const QMap<QString, QString> kSymbols = {{QStringLiteral("gamma"), QStringLiteral("γ")},
                                                    {QStringLiteral("epsilon"), QStringLiteral("ε")},
                                                    {QStringLiteral("alpha"), QStringLiteral("α")}};
    if (spec.sweepKey.isEmpty() || spec.sweepKey == QLatin1String("algorithm")) return spec.valueLabel(index);
    // A swept number as the reader writes numbers (German "γ = 0,5"); a label the file gives stays as it is.
    const QVariant value = spec.sweepValues.value(index);
    const bool number =
        index >= spec.sweepLabels.size() && (value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Int ||
                                             value.typeId() == QMetaType::LongLong);
    const QString label =
        number ? QLocale().toString(value.toDouble(), 'g', QLocale::FloatingPointShortest) : spec.valueLabel(index);
    return QStringLiteral("%1 = %2").arg(kSymbols.value(spec.sweepKey, spec.sweepKey), label);
}

QString seedsShown(const ExperimentResults& results) {
    // A cancelled experiment's lines are over the runs that ended, not over every seed of the file.
    int fewest = 0, most = 0;
    for (const ValueSummary& v : results.values) {
        if (v.runs == 0) continue;
        fewest = fewest == 0 ? v.runs : std::min(fewest, v.runs);
        most = std::max(most, v.runs);
    }
    if (results.values.empty()) return QLocale().toString(static_cast<int>(results.spec.seeds.size()));
    return fewest == most ? QLocale().toString(most)
                          : QStringLiteral("%1–%2").arg(QLocale().toString(fewest), QLocale().toString(most));
}

QChart* learningCurveChart(const ExperimentResults& results, Curve curve, int maxPoints) {
    auto* chart = new QChart();
    // Axis labels as the rest of the window writes numbers (German "0,60", "2.000").
    chart->setLocale(QLocale());
    chart->setLocalizeNumbers(true);
    const ExperimentSpec& spec = results.spec;
    const QString seeds = seedsShown(results);
    chart->setTitle(curve == Curve::MovingAverage
                        ? Text::tr("Reward per step (moving average of %1), mean and 95 % band over %2 seeds")
                              .arg(spec.window)
                              .arg(seeds)
                        : Text::tr("Average reward of the greedy gait, mean and 95 % band over %1 seeds").arg(seeds));
    auto* x = new QValueAxis(chart);
    auto* y = new QValueAxis(chart);
    x->setTitleText(Text::tr("step"));
    y->setTitleText(curve == Curve::MovingAverage ? Text::tr("reward per step")
                                                  : Text::tr("average reward of the cycle"));
    x->setLabelFormat(QStringLiteral("%.0f"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    double low = 0, high = 0, last = 1;
    for (size_t v = 0; v < results.values.size(); ++v) {
        const Band& band =
            curve == Curve::MovingAverage ? results.values[v].movingAverage : results.values[v].cycleAverage;
        if (band.steps.empty()) continue;
        // A few hundred points per line look the same as thousands and keep the SVG and PDF small.
        const size_t stride = std::max<size_t>(1, band.steps.size() / std::max(1, maxPoints));
        auto* mean = new QLineSeries(chart);
        auto* upper = new QLineSeries(chart);
        auto* lower = new QLineSeries(chart);
        for (size_t i = 0; i < band.steps.size(); i += stride) {
            const double step = static_cast<double>(band.steps[i]);
            mean->append(step, band.mean[i]);
            upper->append(step, band.upper[i]);
            lower->append(step, band.lower[i]);
            low = std::min(low, band.lower[i]);
            high = std::max(high, band.upper[i]);
        }
        last = std::max(last, static_cast<double>(band.steps.back()));
        const QColor colour = seriesColour(static_cast<int>(v));
        auto* area = new QAreaSeries(upper, lower);
        QColor fill = colour;
        fill.setAlpha(50);
        area->setBrush(fill);
        area->setPen(Qt::NoPen);
        chart->addSeries(area);
        mean->setName(valueName(spec, static_cast<int>(v)));
        mean->setPen(QPen(colour, 2.5));
        chart->addSeries(mean);
        for (QAbstractSeries* s : {static_cast<QAbstractSeries*>(area), static_cast<QAbstractSeries*>(mean)}) {
            s->attachAxis(x);
            s->attachAxis(y);
        }
        // The legend names the lines; the bands are explained by the title.
        for (QLegendMarker* m : chart->legend()->markers(area)) m->setVisible(false);
    }
    x->setRange(0, last);
    const double margin = (high - low) * 0.05 + 1e-9;
    y->setRange(low - margin, high + margin);
    y->applyNiceNumbers();
    chart->legend()->setAlignment(Qt::AlignRight);
    return chart;
}

}  // namespace crawlerlab::charts

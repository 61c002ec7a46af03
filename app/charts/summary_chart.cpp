// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QCoreApplication>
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
}  // namespace

QChart* summaryBarChart(const ExperimentResults& results) {
    auto* chart = new QChart();
    // Axis labels as the rest of the window writes numbers (German "0,60", "2.000").
    chart->setLocale(QLocale());
    chart->setLocalizeNumbers(true);
    chart->setTitle(Text::tr("Final gait: average reward of the greedy cycle (mean over %1 seeds) and the optimum")
                        .arg(seedsShown(results)));
    // Bars of the first two palette colours, so the learned and the optimal gait read apart at a glance.
    auto* learned = new QBarSet(Text::tr("learned (mean)"));
    auto* optimal = new QBarSet(Text::tr("optimal for this value"));
    learned->setColor(seriesColour(0));
    optimal->setColor(seriesColour(1));
    QStringList categories;
    double high = 0;
    for (size_t v = 0; v < results.values.size(); ++v) {
        const ValueSummary& s = results.values[v];
        *learned << s.finalMean;
        *optimal << s.optimalAverage;
        categories << valueName(results.spec, static_cast<int>(v));
        high = std::max({high, s.finalMean, s.optimalAverage, s.finalUpper});
    }
    auto* series = new QBarSeries(chart);
    series->append(learned);
    series->append(optimal);
    chart->addSeries(series);
    auto* x = new QBarCategoryAxis(chart);
    x->append(categories);
    auto* y = new QValueAxis(chart);
    y->setTitleText(Text::tr("average reward per step"));
    y->setRange(0, high > 0 ? high * 1.1 : 1);
    y->applyNiceNumbers();
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
    chart->legend()->setAlignment(Qt::AlignBottom);
    return chart;
}

}  // namespace crawlerlab::charts

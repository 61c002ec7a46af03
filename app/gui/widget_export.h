// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// File → Export for what is not a chart: a widget (the value table and policy view) painted with
// QWidget::render into a QImage (PNG), through QSvgGenerator (SVG) or into a QPdfWriter (PDF), and a run's
// metric log as CSV. Each returns false and sets `error` ("PATH: reason") when it cannot write.
#include <QString>

class QWidget;

namespace crawlerlab {
class MetricLog;
}

namespace crawlerlab::gui {

/** The widget as it is on screen, the format from the suffix of `path`: .png, .svg or .pdf. */
bool exportWidget(QWidget& widget, const QString& path, QString* error);

/** step,state,action,reward,cumulative,moving_average,epsilon,residual: the rows the log keeps. */
bool writeStepLogCsv(const MetricLog& log, const QString& path, QString* error);

/** episode,end_step,length,return: every episode of the run. */
bool writeEpisodeLogCsv(const MetricLog& log, const QString& path, QString* error);

}  // namespace crawlerlab::gui

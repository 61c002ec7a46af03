// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// File → Export for what is not a chart: a widget (the value table and policy view) painted with
// QWidget::render into a PNG, SVG or PDF (app/export's exportPicture). Returns false and sets `error`
// ("PATH: reason") when it cannot write. (A run's metric log is sdk/runner/step_log_csv.h.)
#include <QString>

class QWidget;

namespace crawlerlab::gui {

/** The widget as it is on screen, the format from the suffix of `path`: .png, .svg or .pdf. */
bool exportWidget(QWidget& widget, const QString& path, QString* error);

}  // namespace crawlerlab::gui

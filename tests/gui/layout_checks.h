// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// What a class sees cut off, found on a window as laid out: a label, a button, a combo box's current text, a
// spin box's value, a group box's or dock's title, a tab that is narrower than its text needs, a tool bar whose
// actions went behind "»", and the value table's legend when it does not fit whole. Each finding names the
// widget (class, object name, text) and the width it needs against the width it has.
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QToolBar>
#include <QToolButton>

#include "app/gui/run/value_table_view.h"

namespace crawlerlab::gui::testing {

/** The widget's text and where it is, for a finding. */
inline QString describe(const QWidget* w, const QString& text) {
    return QStringLiteral("%1 \"%2\" (%3)")
        .arg(QString::fromLatin1(w->metaObject()->className()), text, w->objectName());
}

/** Every visible widget of `root` that shows less than its text. */
inline QStringList clippedWidgets(QWidget& root) {
    QStringList found;
    const auto need = [&](const QWidget* w, const QString& text, int needed, int has) {
        if (needed > has + 1)
            found << QStringLiteral("%1 needs %2 px, has %3").arg(describe(w, text)).arg(needed).arg(has);
    };
    for (QWidget* w : root.findChildren<QWidget*>()) {
        if (!w->isVisibleTo(&root) || !w->isVisible() || w->width() <= 0) continue;
        if (auto* label = qobject_cast<QLabel*>(w)) {
            if (label->text().isEmpty() || label->pixmap().isNull() == false) continue;
            if (label->wordWrap())
                need(w, label->text(), label->heightForWidth(label->width()), label->height());
            else
                need(w, label->text(), label->sizeHint().width(), label->width());
        } else if (auto* button = qobject_cast<QAbstractButton*>(w)) {
            // A tool bar's own "»" and the docks' title buttons have no text of their own.
            if (button->text().isEmpty()) continue;
            need(w, button->text(), button->sizeHint().width(), button->width());
        } else if (auto* combo = qobject_cast<QComboBox*>(w)) {
            if (combo->isEditable() || combo->currentText().isEmpty()) continue;
            QStyleOptionComboBox option;
            option.initFrom(combo);
            option.editable = false;
            const QSize text(combo->fontMetrics().horizontalAdvance(combo->currentText()),
                             combo->fontMetrics().height());
            need(w, combo->currentText(),
                 combo->style()->sizeFromContents(QStyle::CT_ComboBox, &option, text, combo).width(), combo->width());
        } else if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) {
            need(w, spin->text(), spin->minimumSizeHint().width(), spin->width());
        } else if (auto* group = qobject_cast<QGroupBox*>(w)) {
            need(w, group->title(), group->fontMetrics().horizontalAdvance(group->title()) + 16, group->width());
        } else if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            if (dock->titleBarWidget()) continue;
            // The title and its float and close buttons.
            need(w, dock->windowTitle(), dock->fontMetrics().horizontalAdvance(dock->windowTitle()) + 48,
                 dock->width());
        } else if (auto* tabs = qobject_cast<QTabBar*>(w)) {
            for (int i = 0; i < tabs->count(); ++i)
                need(w, tabs->tabText(i), tabs->fontMetrics().horizontalAdvance(tabs->tabText(i)) + 8,
                     tabs->tabRect(i).width());
        } else if (auto* bar = qobject_cast<QToolBar*>(w)) {
            for (QToolButton* extension : bar->findChildren<QToolButton*>(QStringLiteral("qt_toolbar_ext_button")))
                if (extension->isVisible())
                    found << describe(w, QStringLiteral("»")) + QStringLiteral(" hides actions");
        } else if (auto* table = qobject_cast<ValueTableView*>(w)) {
            if (!table->legendFits()) found << describe(w, table->legend()) + QStringLiteral(" cuts its legend");
        }
    }
    return found;
}

}  // namespace crawlerlab::gui::testing

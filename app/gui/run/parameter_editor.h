// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#pragma once

// A form generated from a plugin's ParameterDescriptions: a spin box for a
// number (with its range), a check box for a flag, a combo box for a choice,
// a line edit for text; each with the description's help as its tooltip.
// A setting is shown only while it is used (ParameterDescription::usedWhen:
// the softmax temperature under the softmax rule). The window never knows
// which parameters a plugin has.
#include <QHash>
#include <QWidget>

#include "sdk/plugin/parameter.h"

class QFormLayout;

namespace crawlerlab::gui {

class ParameterEditor : public QWidget {
    Q_OBJECT

public:
    explicit ParameterEditor(QWidget* parent = nullptr);

    /**
     * Replaces the form with one editor per description, showing `values`
     * (defaults where a key is missing). Keys in `hiddenKeys` get no editor
     * (the window edits the grid world's "world" with its own chooser).
     */
    void setDescriptions(const ParameterDescriptions& descriptions, const ParameterSet& values,
                         const QStringList& hiddenKeys = {});

    /** The edited values of every described key, hidden ones with the values given. */
    ParameterSet values() const { return values_; }

    /** The editor widget of `key`, or null (for tests and for adding to a tooltip). */
    QWidget* editorFor(const QString& key) const { return editors_.value(key); }

    /** Sets `key` as if the user had edited it (emits valueChanged when it changed). */
    void setValue(const QString& key, const QVariant& value);

signals:
    void valueChanged(const QString& key, const QVariant& value);
    /** A typed value was not taken; `message` says why ("γ (discount) takes numbers from 0 to 1: …"). */
    void inputRefused(const QString& message);

private:
    void showUsedRows();
    QWidget* createEditor(const ParameterDescription& description, const QVariant& value);
    void store(const QString& key, const QVariant& value);

    QFormLayout* form_;
    ParameterSet values_;
    ParameterDescriptions descriptions_;
    QHash<QString, QWidget*> editors_;
};

}  // namespace crawlerlab::gui
